/**
 * Encoder for the EAC R11 block (and so RG11: one block per channel), see eac.ts.
 *
 * A block is (base, multiplier, table) and sixteen 3-bit indices; texel i decodes to
 * clamp(8·base + 4 + modifier[table][index]·8·multiplier). For a given table and multiplier the
 * best base is nearly the one that centres the table's span on the block's span, and each texel
 * then takes its nearest value. So:
 * - `fast`: every table, the multiplier that makes the table's span cover the block's, the
 *   centred base and a least-squares refit of it for the indices it gives, for the
 *   multipliers just below and just above the ideal (real-valued) one: up to 64 candidates;
 * - `high`: every table, multipliers within 2 of that one, and for each the centred base, a
 *   least-squares refit of the base for the indices it gives, and its two neighbours.
 * Values are 11-bit (0..2047) floats, so the encoder uses the precision the source has rather
 * than an 8-bit copy of it: the reason EAC beats BC5 on smooth normals.
 *
 * The encoder holds its scratch memory, so encoding a block allocates nothing.
 */
import { blocksAcross } from '../../blocks';
import { EAC_MODIFIERS } from './eac';

export type EACQuality = 'fast' | 'high';

const MULTIPLIER_RADIUS = 2;

/** Each table's lowest and highest modifier. */
const TABLE_SPAN = EAC_MODIFIERS.map((m) => [Math.min(...m), Math.max(...m)] as const);

export class EACBlockEncoder {
  private readonly indices = new Uint8Array(16);
  private readonly bestIndices = new Uint8Array(16);
  private readonly palette = new Int32Array(8);
  private bestError = Infinity;
  private best = { base: 0, multiplier: 0, table: 0 };

  constructor(private readonly quality: EACQuality = 'fast') {}

  get lastError(): number {
    return this.bestError;
  }

  /** Encodes 16 values (0..2047, row-major texel y·4 + x) into out[offset..offset+7]. */
  encode(values: Float32Array, out: Uint8Array, offset: number): void {
    let lo = Infinity,
      hi = -Infinity;
    for (let i = 0; i < 16; i++) {
      if (values[i] < lo) lo = values[i];
      if (values[i] > hi) hi = values[i];
    }
    this.bestError = Infinity;
    for (let table = 0; table < 16; table++) {
      const [mLo, mHi] = TABLE_SPAN[table];
      // Multiplier m spans (mHi − mLo)·8·m; multiplier 0 spans mHi − mLo (modifiers unscaled).
      const ideal = (hi - lo) / ((mHi - mLo) * 8);
      const centre = Math.min(15, Math.max(0, Math.round(ideal)));
      // fast: the multipliers either side of the ideal one; high: MULTIPLIER_RADIUS around it.
      const from = this.quality === 'high' ? Math.max(0, centre - MULTIPLIER_RADIUS) : Math.min(15, Math.floor(ideal));
      const to = this.quality === 'high' ? Math.min(15, centre + MULTIPLIER_RADIUS) : Math.min(15, Math.ceil(ideal));
      for (let multiplier = from; multiplier <= to; multiplier++) {
        const scale = multiplier === 0 ? 1 : 8 * multiplier;
        // Base that puts the middle of the table's span on the middle of the block's.
        const base = clampBase(((lo + hi) / 2 - 4 - ((mLo + mHi) / 2) * scale) / 8);
        this.consider(values, base, multiplier, table);
        const refit = this.refitBase(values, multiplier, table);
        if (this.quality === 'high') {
          for (let b = refit - 1; b <= refit + 1; b++) if (b !== base && b >= 0 && b <= 255) this.consider(values, b, multiplier, table);
        } else if (refit !== base) {
          this.consider(values, refit, multiplier, table);
        }
      }
    }
    this.write(out, offset);
  }

  /** The base that minimises the squared error for the indices last assigned (by consider). */
  private refitBase(values: Float32Array, multiplier: number, table: number): number {
    const scale = multiplier === 0 ? 1 : 8 * multiplier;
    const modifiers = EAC_MODIFIERS[table];
    let sum = 0;
    for (let i = 0; i < 16; i++) sum += values[i] - 4 - modifiers[this.indices[i]] * scale;
    return clampBase(sum / 16 / 8);
  }

  private consider(values: Float32Array, base: number, multiplier: number, table: number): void {
    const modifiers = EAC_MODIFIERS[table];
    const scale = multiplier === 0 ? 1 : 8 * multiplier;
    const p = this.palette;
    for (let k = 0; k < 8; k++) {
      const v = base * 8 + 4 + modifiers[k] * scale;
      p[k] = v < 0 ? 0 : v > 2047 ? 2047 : v;
    }
    let total = 0;
    for (let i = 0; i < 16; i++) {
      let bestK = 0,
        bestE = Infinity;
      for (let k = 0; k < 8; k++) {
        const d = p[k] - values[i];
        if (d * d < bestE) {
          bestE = d * d;
          bestK = k;
        }
      }
      this.indices[i] = bestK;
      total += bestE;
    }
    if (total < this.bestError) {
      this.bestError = total;
      this.best = { base, multiplier, table };
      this.bestIndices.set(this.indices);
    }
  }

  private write(out: Uint8Array, offset: number): void {
    const { base, multiplier, table } = this.best;
    out[offset] = base;
    out[offset + 1] = (multiplier << 4) | table;
    // Indices from bit 47 down, texels column by column: k = 4x + y holds texel y·4 + x.
    let high = 0,
      low = 0;
    for (let k = 0; k < 16; k++) {
      const index = this.bestIndices[(k & 3) * 4 + (k >> 2)];
      if (k < 8) high = (high << 3) | index;
      else low = (low << 3) | index;
    }
    out[offset + 2] = (high >>> 16) & 255;
    out[offset + 3] = (high >>> 8) & 255;
    out[offset + 4] = high & 255;
    out[offset + 5] = (low >>> 16) & 255;
    out[offset + 6] = (low >>> 8) & 255;
    out[offset + 7] = low & 255;
  }
}

function clampBase(v: number): number {
  return Math.min(255, Math.max(0, Math.round(v)));
}

/**
 * Encodes one channel of an image to R11 blocks: `values` holds `channels` floats per texel
 * (0..2047), row-major; `channel` picks which.
 */
export function encodeEACChannel(
  values: Float32Array,
  width: number,
  height: number,
  options: { channel?: number; channels?: number; quality?: EACQuality; onProgress?: (fraction: number) => void } = {},
): Uint8Array {
  const { channel = 0, channels = 1, quality = 'fast', onProgress } = options;
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * 8);
  const encoder = new EACBlockEncoder(quality);
  const block = new Float32Array(16);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      // Blocks over the edge repeat the last row and column, as readBlock does for BC.
      for (let y = 0; y < 4; y++) {
        const sy = Math.min(by * 4 + y, height - 1);
        for (let x = 0; x < 4; x++) {
          const sx = Math.min(bx * 4 + x, width - 1);
          block[y * 4 + x] = values[(sy * width + sx) * channels + channel];
        }
      }
      encoder.encode(block, out, (by * bw + bx) * 8);
    }
    if (onProgress && (by % 8 === 7 || by === bh - 1)) onProgress((by + 1) / bh);
  }
  return out;
}
