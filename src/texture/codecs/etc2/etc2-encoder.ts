/**
 * The ETC2 RGB block encoder (format and modes: see etc2.ts).
 *
 * Per block it builds one candidate of each mode family and keeps the one whose *decoded* block
 * (decoded by decodeETC2Block itself, so the encoder cannot disagree with the decoder) has the
 * smallest error:
 * - individual and differential (ETC1): for each flip, each sub-block's mean colour as the base,
 *   every intensity table; `high` then moves each base channel one step at a time while it helps
 *   and, where the two differential bases are too far apart, pulls one towards the other;
 * - planar: the least-squares plane through the texels, channel by channel, rounded to 676;
 *   `high` moves each of its nine values one step at a time while it helps;
 * - T and H: the texels split in two along their principal axis, each half's mean a 444 colour,
 *   every distance (`high` also a 2-means split, then a one-step search on both colours of the
 *   best T and the best H, with the neighbouring distances).
 *
 * This file is the order of the race and the image loop. What "error" means, and the judging of
 * each candidate, are in etc2-candidates.ts; the fits in etc2-sub-blocks.ts (individual and
 * differential), etc2-planar.ts and etc2-th-modes.ts; codes and their 8-bit values in
 * etc2-quantise.ts; the block's bits in etc2-pack.ts.
 */
import { blocksAcross, readBlock, readNormalBlock } from '../../blocks';
import { ETC2_BLOCK_BYTES, type ETC2Mode } from './etc2';
import { ETC2Candidates, type ETC2Metric, type ETC2Quality } from './etc2-candidates';
import { tryPlanar } from './etc2-planar';
import { SubBlockModes } from './etc2-sub-blocks';
import { THModes } from './etc2-th-modes';

export type { ETC2Metric, ETC2Quality } from './etc2-candidates';

export interface ETC2EncodeOptions {
  quality?: ETC2Quality;
  metric?: ETC2Metric;
  /** Channel weights for the `rgb` metric and for the principal axis; [1, 1, 0] ignores blue. */
  weights?: readonly [number, number, number];
  /** Modes the encoder may use (all by default); for tests and for measuring what each gives. */
  modes?: readonly ETC2Mode[];
  /**
   * The source normals (xyz floats per texel of the image) for the normal metrics to aim at,
   * instead of the normals the 8-bit texels stand for.
   */
  normals?: Float32Array;
  onProgress?: (fraction: number) => void;
}

const ALL_MODES: readonly ETC2Mode[] = ['individual', 'differential', 'T', 'H', 'planar'];

export class ETC2BlockEncoder {
  private readonly modes: ReadonlySet<ETC2Mode>;
  private readonly candidates: ETC2Candidates;
  private readonly subBlocks: SubBlockModes;
  private readonly th: THModes;

  constructor(options: ETC2EncodeOptions = {}) {
    const metric = options.metric ?? 'rgb';
    const weights = options.weights ?? (metric === 'normal-xy' ? [1, 1, 0] : [1, 1, 1]);
    this.candidates = new ETC2Candidates(options.quality ?? 'fast', metric, weights);
    this.modes = new Set(options.modes ?? ALL_MODES);
    this.subBlocks = new SubBlockModes(this.candidates);
    this.th = new THModes(this.candidates);
  }

  /** Error of the block last encoded (the metric's sum plus the worst-texel term). */
  get lastError(): number {
    return this.candidates.bestError;
  }

  /** Mode of the block last encoded. */
  get lastMode(): ETC2Mode {
    return this.candidates.bestMode;
  }

  /**
   * Encodes 16 RGB texels (48 floats, 0..255, row-major) into out[offset..offset+7]; `normals`
   * (48 floats, unit xyz) are the targets of the normal metrics when given.
   */
  encode(texels: Float32Array, out: Uint8Array, offset: number, normals?: Float32Array): void {
    const modes = this.modes,
      candidates = this.candidates;
    candidates.start(texels, normals);
    if (modes.has('individual') || modes.has('differential')) this.subBlocks.tryETC1(modes.has('individual'), modes.has('differential'));
    if (modes.has('planar')) tryPlanar(candidates);
    if (modes.has('T') || modes.has('H')) this.th.tryTH(modes.has('T'), modes.has('H'));
    out.set(candidates.best, offset);
  }
}

/** Encodes an RGBA8 image (alpha ignored) to ETC2 RGB blocks. */
export function encodeETC2(rgba: Uint8Array, width: number, height: number, options: ETC2EncodeOptions = {}): Uint8Array {
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * ETC2_BLOCK_BYTES);
  const encoder = new ETC2BlockEncoder(options);
  const texels = new Float32Array(48);
  const normals = options.normals && options.metric && options.metric !== 'rgb' ? new Float32Array(48) : undefined;
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      readBlock(rgba, width, height, bx, by, texels);
      if (normals && options.normals) readNormalBlock(options.normals, width, height, bx, by, normals);
      encoder.encode(texels, out, (by * bw + bx) * ETC2_BLOCK_BYTES, normals);
    }
    if (options.onProgress && (by % 8 === 7 || by === bh - 1)) options.onProgress((by + 1) / bh);
  }
  return out;
}
