/**
 * Which way green points: a guess, from the normals alone, whether a map is OpenGL-style
 * (green = +v, up in the picture; what the lesson expects) or DirectX-style (green = down).
 *
 * Why it can be told: a normal map baked from a surface z = h(u, v) holds n ∝ (−∂h/∂u, −∂h/∂v, 1),
 * so the slope field g = (−nx/nz, −ny/nz) is a gradient and its curl ∂gx/∂v − ∂gy/∂u is zero:
 * the mixed partials ∂²h/∂u∂v agree. Read with green the wrong way up, gy changes sign, and the
 * curl becomes ∂gx/∂v + ∂gy/∂u = 2 ∂²h/∂u∂v instead. So with a = ∂gx/∂v and b = ∂gy/∂u as read
 * in the OpenGL convention, a ≈ b means OpenGL and a ≈ −b means DirectX; the statistic
 *   s = Σ a·b / Σ (a² + b²) / 2,   in [−1, 1],
 * is +1 for a perfect OpenGL map, −1 for a perfect DirectX one, and its size is the confidence.
 *
 * When it cannot tell, and says so (confidence near 0): surfaces with no mixed slope (ridges
 * along u or v only, h = f(u) + g(v)), flat maps, and maps that are not the gradient of any
 * height (painted detail, noise in the normals themselves). It is a guess either way: a map can
 * be integrable in neither convention (a hand-edited one) and still be meant as one of them.
 */
import type { NormalField } from './normal-map';

export type GreenConvention = 'opengl' | 'directx';

export interface GreenGuess {
  /** The likelier convention, or null when the evidence is too weak to say. */
  convention: GreenConvention | null;
  /** |s|, 0 (no evidence) to 1 (the mixed slopes agree exactly in one convention). */
  confidence: number;
  /** s itself: > 0 leans OpenGL, < 0 DirectX. */
  statistic: number;
  /** Texels whose neighbourhood was used. */
  texels: number;
  /** A sentence for the page, stated as the guess it is. */
  message: string;
}

/** Below this confidence the guess is withheld. */
export const MIN_CONFIDENCE = 0.2;
/** Slopes are read as −n/nz; nz is held at least this far from 0 so grazing texels do not dominate. */
const MIN_NZ = 0.1;

/** Guesses the green convention of a map of unit normals (rows top first, green read as +v). */
export function detectGreenConvention(field: NormalField): GreenGuess {
  const { width, height, normals } = field;
  const gx = new Float32Array(width * height);
  const gy = new Float32Array(width * height);
  for (let i = 0; i < width * height; i++) {
    const nz = Math.max(MIN_NZ, normals[3 * i + 2]);
    gx[i] = -normals[3 * i] / nz;
    gy[i] = -normals[3 * i + 1] / nz;
  }
  let cross = 0,
    squares = 0,
    texels = 0;
  for (let row = 1; row < height - 1; row++) {
    for (let column = 1; column < width - 1; column++) {
      const i = row * width + column;
      // Central differences; v grows up the picture, so ∂/∂v is (row above − row below) / 2.
      const a = (gx[i - width] - gx[i + width]) / 2;
      const b = (gy[i + 1] - gy[i - 1]) / 2;
      cross += a * b;
      squares += (a * a + b * b) / 2;
      texels++;
    }
  }
  const statistic = squares > 1e-12 ? cross / squares : 0;
  const confidence = Math.abs(statistic);
  const convention: GreenConvention | null = texels === 0 || confidence < MIN_CONFIDENCE ? null : statistic > 0 ? 'opengl' : 'directx';
  const percent = Math.round(confidence * 100);
  const message =
    convention === 'opengl'
      ? `Probably OpenGL-style, green up (confidence ${percent} %): the map's slopes fit a height field with green up, not down.`
      : convention === 'directx'
        ? `Probably DirectX-style, green down (confidence ${percent} %): the slopes fit a height field only with green flipped. Flip green to use it here.`
        : `Cannot tell which way green points (confidence ${percent} %): the map's slopes do not pin it down (no slopes across both axes, or not the slopes of any height field).`;
  return { convention, confidence, statistic, texels, message };
}

/** The same map with green flipped: DirectX-style to OpenGL-style and back. */
export function flipGreen(field: NormalField): NormalField {
  const normals = new Float32Array(field.normals);
  for (let i = 1; i < normals.length; i += 3) normals[i] = -normals[i];
  return { width: field.width, height: field.height, normals };
}
