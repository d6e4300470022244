/**
 * The fixed poses of a check: which meshes, seen from where, lit from where. The same poses for
 * the student's shader, the solution and every known mistake, so their pictures can be compared
 * pixel for pixel. Pure data.
 *
 * - Views: the cube from two opposite corners, so that all six faces are seen (three each); for
 *   lit steps also the cube under a non-uniform scale after a rotation (there mat3(model) leaves
 *   N and T neither unit nor perpendicular, which is where a missing normalize() shows); for
 *   the TBN steps also two quads whose UVs mirror each other (the right one's tangent points
 *   the other way, so a frame built from world axes shows).
 * - Colour poses: per view a light from in front of the faces seen (N·L > 0 on each) and the
 *   opposite light (N·L < 0 on each): both signs of N·L on every face.
 * - Probe views (maps whose z is rebuilt from x and y): the cube once more, its normal map
 *   replaced by a probe that holds every (x, y) of the square, a fifth of them outside the unit
 *   circle, as a coarse encoder writes them (the built-in maps' Z-stripped DXT1 stays inside it:
 *   the wavy one reaches x² + y² = 0.53 at most). Only there does sqrt(1 − x² − y²) without its
 *   clamp meet a negative number.
 * - Normal poses (lit steps): per view six lights along ±X, ±Y, ±Z over a white texture. With
 *   colour = ambient + (1 − ambient)·max(N·L, 0), the light from +X minus the light from −X is
 *   (1 − ambient)·N.x (max(a, 0) − max(−a, 0) = a): the normal the shader lights with, read
 *   back from its own output, whatever the code that made it.
 */
import type { View } from '../scene/scene';
import type { ExerciseKind } from './starters';

export type CheckMesh = 'cube' | 'scaled-cube' | 'mirrored';

export interface CheckView {
  mesh: CheckMesh;
  camera: Pick<View, 'yaw' | 'pitch' | 'distance'>;
  /** Which of the step's normal maps (step 6 shows two: DXT1 and Z-stripped DXT1), as an index. */
  map: number;
  /** Drawn with the probe map (probeNormalMap) in place of the map's own texture. */
  probe: boolean;
}

export interface Pose {
  /** Index into the plan's views. */
  view: number;
  light: Pick<View, 'lightAzimuth' | 'lightElevation'>;
  /** The colour texture, or white (normal poses: only the light varies). */
  albedo: 'texture' | 'white';
  /** For normal poses, which axis light: 0 +X, 1 −X, 2 +Y, 3 −Y, 4 +Z, 5 −Z. */
  axis: number | null;
}

export interface PosePlan {
  width: number;
  height: number;
  views: CheckView[];
  poses: Pose[];
}

/** The float targets' size: enough pixels that a face of the cube shows its bumps (the map is minified, not averaged away). */
export const CHECK_SIZE = 96;

const CORNER_A = { yaw: -35, pitch: 25, distance: 5 }; // sees −X, +Y, +Z
const CORNER_B = { yaw: 145, pitch: -25, distance: 5 }; // sees +X, −Y, −Z
const MIRRORED = { yaw: 15, pitch: 10, distance: 3.6 };

/** Lights in front of what each camera sees; the opposite light is the other sign of N·L. */
const FRONT_LIGHT: Readonly<Record<string, Pick<View, 'lightAzimuth' | 'lightElevation'>>> = {
  a: { lightAzimuth: -10, lightElevation: 40 },
  b: { lightAzimuth: 170, lightElevation: -40 },
  mirrored: { lightAzimuth: 30, lightElevation: 30 },
};

/** ±X, ±Y, ±Z as azimuth and elevation (src/scene/camera.ts: 0° azimuth is +Z, 90° is +X). */
export const AXIS_LIGHTS: ReadonlyArray<Pick<View, 'lightAzimuth' | 'lightElevation'>> = [
  { lightAzimuth: 90, lightElevation: 0 },
  { lightAzimuth: -90, lightElevation: 0 },
  { lightAzimuth: 0, lightElevation: 90 },
  { lightAzimuth: 0, lightElevation: -90 },
  { lightAzimuth: 0, lightElevation: 0 },
  { lightAzimuth: 180, lightElevation: 0 },
];

export function opposite(light: Pick<View, 'lightAzimuth' | 'lightElevation'>): Pick<View, 'lightAzimuth' | 'lightElevation'> {
  const azimuth = light.lightAzimuth + 180;
  return { lightAzimuth: azimuth > 180 ? azimuth - 360 : azimuth, lightElevation: -light.lightElevation };
}

export interface PlanOptions {
  /** How many normal maps the step shows (each gets every view). */
  maps?: number;
  /** The maps (indices) whose z the shader rebuilds from x and y: they get a probe view too. */
  probes?: readonly number[];
  size?: number;
}

/** The poses of an exercise of `kind`. */
export function planPoses(kind: ExerciseKind, options: PlanOptions = {}): PosePlan {
  const { maps = 1, probes = [], size = CHECK_SIZE } = options;
  const lit = kind !== 'unlit';
  const views: Array<CheckView & { light: keyof typeof FRONT_LIGHT }> = [];
  for (let map = 0; map < maps; map++) {
    const view = (mesh: CheckMesh, camera: CheckView['camera'], light: keyof typeof FRONT_LIGHT, probe = false) =>
      views.push({ mesh, camera, light, map, probe });
    view('cube', CORNER_A, 'a');
    view('cube', CORNER_B, 'b');
    if (lit) {
      view('scaled-cube', CORNER_A, 'a');
      view('scaled-cube', CORNER_B, 'b');
    }
    if (kind === 'tbn') view('mirrored', MIRRORED, 'mirrored');
    if (probes.includes(map)) view('cube', CORNER_A, 'a', true);
  }
  const poses: Pose[] = [];
  views.forEach((view, index) => {
    const front = FRONT_LIGHT[view.light];
    poses.push({ view: index, light: front, albedo: 'texture', axis: null });
    if (!lit) return; // no light in the shader: one picture per view says everything
    poses.push({ view: index, light: opposite(front), albedo: 'texture', axis: null });
    AXIS_LIGHTS.forEach((light, axis) => poses.push({ view: index, light, albedo: 'white', axis }));
  });
  return { width: size, height: size, views: views.map(({ mesh, camera, map, probe }) => ({ mesh, camera, map, probe })), poses };
}

/** The probe's texels per side. */
export const PROBE_SIZE = 16;

/**
 * The probe map, RGBA8 rows (GL's order, bottom first; it is symmetric in what it tests): red and
 * green step through [0, 1] so that x and y, unpacked, cover the square [−1, 1]²; blue is 0, as
 * in a Z-stripped map. Sampled nearest, so no texel is averaged back into the circle.
 */
export function probeNormalMap(size = PROBE_SIZE): Uint8Array {
  const rgba = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const i = 4 * (y * size + x);
      rgba[i] = Math.round((255 * (x + 0.5)) / size);
      rgba[i + 1] = Math.round((255 * (y + 0.5)) / size);
      rgba[i + 2] = 0;
      rgba[i + 3] = 255;
    }
  }
  return rgba;
}
