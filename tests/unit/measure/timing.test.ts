/**
 * A timing run's statistics, plan and words: seeded intervals that cover the true ratio, samples
 * paired with the reference to cancel the load, each probe timed once, and "no measurable
 * difference" where an interval holds 1.
 */
import { describe, expect, it } from 'vitest';
import { composeShader } from '../../../src/shader/compose';
import { CHUNKS, CUBE_FRAGMENT } from '../../../src/shader/lesson-shaders';
import { tileImage, tileLevel } from '../../../src/measure/big-texture';
import { costText, harnessLines } from '../../../src/measure/cost-text';
import { FORMAT_REFERENCES, planTiming, programDefines, REFERENCE_PROBE, type Probe, type TimingPlan } from '../../../src/measure/probes';
import { syntheticFragment } from '../../../src/measure/shaders';
import { bootstrapMedian, containsOne, median, pairedRatio, quantile, seededRandom, shuffled } from '../../../src/measure/stats';
import { summarise, verdict, type ProbeResult, type TimingRun } from '../../../src/measure/timing';
import { COST_VARIANTS } from '../../../src/measure/variants';
import type { DDSImage } from '../../../src/texture/containers/dds';

describe('the statistics of a timing run', () => {
  it('draws the same random numbers from the same seed, and shuffles into a permutation', () => {
    const a = seededRandom(42),
      b = seededRandom(42),
      c = seededRandom(43);
    const first = Array.from({ length: 5 }, a);
    expect(Array.from({ length: 5 }, b)).toEqual(first);
    expect(Array.from({ length: 5 }, c)).not.toEqual(first);
    for (const x of first) expect(x >= 0 && x < 1).toBe(true);
    const items = Array.from({ length: 20 }, (_, i) => i);
    const order = shuffled(items, seededRandom(1));
    expect([...order].sort((x, y) => x - y)).toEqual(items);
    expect(order).not.toEqual(items);
  });

  it('takes medians and interpolated quantiles', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(quantile([0, 10], 0.25)).toBe(2.5);
    expect(quantile([1, 2, 3, 4, 5], 0.975)).toBeCloseTo(4.9, 10);
  });

  it('gives a point interval where every repeat agrees, and none from nothing', () => {
    expect(bootstrapMedian([2, 2, 2, 2])).toEqual({ value: 2, low: 2, high: 2 });
    expect(bootstrapMedian([])).toBeNull();
    expect(bootstrapMedian([1, Number.NaN])).toBeNull();
  });

  /** 31 repeats of a reference with ±5 % noise per sample, and a sample `ratio` times it with its own noise. */
  function pair(seed: number, ratio: number) {
    const random = seededRandom(seed);
    const noise = () => 1 + 0.1 * (random() - 0.5);
    const reference = Array.from({ length: 31 }, () => 10 * noise());
    return { sample: reference.map((r) => ratio * r * noise()), reference };
  }

  it('covers the true ratio about 95 times in 100, and 1 rarely when the true ratio is 1.1', () => {
    let covered = 0,
      sameCovered = 0,
      slowerFound = 0;
    const seeds = 100;
    for (let seed = 1; seed <= seeds; seed++) {
      const slower = pair(seed, 1.1),
        same = pair(seed + 10_000, 1);
      const ratio = pairedRatio(slower.sample, slower.reference, { resamples: 500, seed })!;
      if (ratio.low <= 1.1 && ratio.high >= 1.1) covered++;
      if (verdict(ratio) === 'slower') slowerFound++;
      if (verdict(pairedRatio(same.sample, same.reference, { resamples: 500, seed })) === 'same') sameCovered++;
    }
    // The percentile bootstrap of a median over 31 repeats: close to its nominal 95 % (binomial spread ±2 % at 100 tries).
    expect(covered / seeds).toBeGreaterThan(0.88);
    expect(sameCovered / seeds).toBeGreaterThan(0.88);
    expect(slowerFound / seeds).toBeGreaterThan(0.95); // a 10 % difference under 5 % noise is seen
  });

  it('says slower, faster or the same, and gives nothing where there is nothing to divide by', () => {
    const { reference } = pair(3, 1);
    expect(
      verdict(
        pairedRatio(
          reference.map((r) => 1.3 * r),
          reference,
        ),
      ),
    ).toBe('slower');
    expect(
      verdict(
        pairedRatio(
          reference.map((r) => 0.7 * r),
          reference,
        ),
      ),
    ).toBe('faster');
    expect(containsOne(pairedRatio(reference, reference)!)).toBe(true);
    expect(verdict(null)).toBe('unknown');
    expect(pairedRatio([1], [0])).toBeNull();
    expect(() => pairedRatio([1, 2], [1])).toThrow(RangeError);
  });
});

describe('what the samples of a run say', () => {
  const probe = (id: string, kind: Probe['kind'], reference: string | null): Probe => ({
    id,
    kind,
    format: 'rgba8',
    texture: 'rgba8',
    sampling: 'magnified',
    defines: {},
    reference,
  });
  const plan: TimingPlan = {
    probes: [
      probe('empty', 'empty', null),
      probe('constant', 'constant', null),
      probe(REFERENCE_PROBE, 'lab', null),
      probe('double', 'lab', REFERENCE_PROBE),
      probe('other-ref', 'lab', null),
      probe('vs-other', 'lab', 'other-ref'),
    ],
    rows: new Map(),
  };
  const run = { method: 'timer-query', size: 100, draws: 1, drawsAsked: 1, repeats: 9, seed: 1, textures: {}, wallMs: 0 } as const;

  /**
   * Shading 10 ms for the reference, 20 for "double", 15 for "other-ref" and 30 for "vs-other";
   * the constant shader 1 ms, the empty draws 0.1 ms; each repeat under a load factor of its own
   * (everything in it 1 to 3 times slower), as on a shared machine.
   */
  function samples(load: (r: number) => number) {
    const shading: Record<string, number> = { empty: -0.9, constant: 0, reference: 10, double: 20, 'other-ref': 15, 'vs-other': 30 };
    const ms = new Map<string, number[]>(),
      anchors = new Map<string, number[]>();
    for (const [id, s] of Object.entries(shading)) {
      ms.set(
        id,
        Array.from({ length: run.repeats }, (_, r) => load(r) * (s + 1)),
      );
      anchors.set(
        id,
        Array.from({ length: run.repeats }, (_, r) => load(r) * 11),
      );
    }
    return { ms, anchors };
  }

  it('subtracts the fixed cost, pairs each sample with the reference around it, and so cancels the load', () => {
    const result = summarise(
      plan,
      samples((r) => 1 + (r % 3)),
      () => 1e6,
      run,
    );
    const by = (id: string) => result.probes.find((p) => p.id === id)!;
    expect(result.constantShare).toBeCloseTo(1 / 11, 12);
    expect(result.fixedShare).toBeCloseTo(0.1 / 11, 12);
    for (const [id, ratio] of [
      ['double', 2],
      ['vs-other', 2],
    ] as const) {
      expect(by(id).ratio!.value).toBeCloseTo(ratio, 10);
      expect(by(id).ratio!.high - by(id).ratio!.low).toBeLessThan(1e-9); // the load is gone from the ratio
    }
    expect(by('reference').ratio).toBeNull();
    expect(by('constant').nsPerFragment).toBeNull();
    // 1e6 fragments: ms × 1e6 / 1e6 = ns per fragment; shading of the reference under loads 1, 2, 3 → median 20.
    expect(by('reference').nsPerFragment!.value).toBeCloseTo(20, 10);
    expect(by('double').grossNsPerFragment).toBeCloseTo(42, 10);
  });

  it('keeps one slow sample of the constant shader from spoiling its repeat', () => {
    const clean = samples(() => 1);
    clean.ms.get('constant')![4] = 50; // a busy moment: the constant took longer than the reference
    const result = summarise(plan, clean, () => 1e6, run);
    expect(result.probes.find((p) => p.id === 'double')!.ratio!.value).toBeCloseTo(2, 10);
  });
});

describe('the timing plan', () => {
  const plan = planTiming(COST_VARIANTS, [16, 64]);
  const byId = new Map(plan.probes.map((p) => [p.id, p]));

  it('times the harness’s own probes, each probe once, and gives every row its probes', () => {
    for (const id of ['empty', 'constant', REFERENCE_PROBE, 'reference-again', 'loop-16', 'loop-64']) expect(byId.has(id)).toBe(true);
    expect(new Set(plan.probes.map((p) => p.id)).size).toBe(plan.probes.length);
    expect([...plan.rows.keys()]).toEqual(COST_VARIANTS.map((v) => v.id));
    expect(byId.get('loop-64')).toMatchObject({ kind: 'synthetic', iterations: 64, reference: REFERENCE_PROBE });
  });

  it('shares one probe between rows that compile to the same program, whatever their mesh', () => {
    expect(plan.rows.get('reference')!.magnified).toBe(REFERENCE_PROBE);
    expect(plan.rows.get('sphere')!.magnified).toBe(REFERENCE_PROBE);
    expect(plan.rows.get('scaled-model-matrix')!.magnified).toBe(REFERENCE_PROBE);
    expect(plan.rows.get('sphere-derivative-tbn')!.magnified).toBe(plan.rows.get('derivative-tbn')!.magnified);
    // The normal matrix is a define of its own (the vertex shader's), so it is a program of its own.
    expect(byId.get(plan.rows.get('scaled-normal-matrix')!.magnified)!.defines).toMatchObject({ NORMAL_MATRIX: true });
    expect(plan.rows.get('no-normalize')!.minified).toBeNull();
  });

  it('times each format magnified and minified, against RGBA8 from a texture of its own', () => {
    const rows = plan.rows.get('bc1-xy-high')!;
    expect(rows).toEqual({ magnified: 'bc1-xy:magnified', minified: 'bc1-xy:minified' });
    expect(plan.rows.get('bc1-xy-fast')).toEqual(rows); // the format is timed, not the encoder
    expect(byId.get(rows.magnified)).toMatchObject({
      format: 'bc1-xy',
      texture: 'bc1-xy',
      reference: FORMAT_REFERENCES.magnified,
      defines: { Z_FROM_XY: true },
    });
    expect(byId.get(FORMAT_REFERENCES.minified)).toMatchObject({ format: 'rgba8', sampling: 'minified', reference: null });
    expect(byId.get(FORMAT_REFERENCES.magnified)!.texture).not.toBe(byId.get(REFERENCE_PROBE)!.texture);
    expect(programDefines({ format: 'bc3n', effects: {}, defines: {} })).toMatchObject({
      NORMAL_XY_AG: true,
      NORMAL_MAP: true,
      DIFFUSE: true,
    });
  });
});

describe('the big texture for timing a format', () => {
  /** An image whose every unit (block, or RGBA8 texel) is numbered: its first byte is its index. */
  function numbered(format: DDSImage['format'], width: number, unitBytes: number, side: number): DDSImage {
    const levels = [];
    for (let w = width; w >= 1; w >>= 1) {
      const units = Math.max(1, w / side) ** 2;
      const data = new Uint8Array(units * unitBytes);
      for (let u = 0; u < units; u++) data[u * unitBytes] = u;
      levels.push({ width: w, height: w, data });
    }
    return { format, width, height: width, levels, srgb: false };
  }

  it('repeats the blocks across and down, and stops the chain where a tile is under a block', () => {
    const image = numbered('bc1', 16, 8, 4); // 4 × 4 blocks at level 0
    const big = tileImage(image, 4);
    expect(big.width).toBe(64);
    expect(big.levels.map((l) => l.width)).toEqual([64, 32, 16]); // 16, 8, 4 tiled; the 2×2 and 1×1 levels have no whole block
    const level = big.levels[0];
    const across = 16; // blocks per row of the big level
    for (const [bx, by] of [
      [0, 0],
      [5, 0],
      [3, 9],
      [15, 15],
    ]) {
      expect(level.data[(by * across + bx) * 8]).toBe((by % 4) * 4 + (bx % 4));
    }
    expect(level.data.byteLength).toBe(16 * image.levels[0].data.byteLength);
  });

  it('tiles RGBA8 texel by texel, with the same chain as the block formats', () => {
    const big = tileImage(numbered('rgba8', 8, 4, 1), 2);
    expect(big.levels.map((l) => l.width)).toEqual([16, 8]);
    expect(big.levels[0].data[(3 * 16 + 9) * 4]).toBe(3 * 8 + 1);
  });

  it('is exact for the mip chain: the mip of a tiled level is the tiled mip', () => {
    const random = seededRandom(5);
    const w = 8;
    const level0 = { width: w, height: w, data: Uint8Array.from({ length: w * w * 4 }, () => Math.floor(random() * 64) * 4) };
    const boxFilter = (l: { width: number; data: Uint8Array }) => {
      const half = l.width / 2;
      const out = new Uint8Array(half * half * 4);
      for (let y = 0; y < half; y++)
        for (let x = 0; x < half; x++)
          for (let c = 0; c < 4; c++) {
            const at = (dx: number, dy: number) => l.data[((2 * y + dy) * l.width + 2 * x + dx) * 4 + c];
            out[(y * half + x) * 4 + c] = (at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1)) / 4; // multiples of 4: exact
          }
      return { width: half, height: half, data: out };
    };
    const tiledThenFiltered = boxFilter(tileLevel('rgba8', level0, 4));
    const filteredThenTiled = tileLevel('rgba8', boxFilter(level0), 4);
    expect(tiledThenFiltered.data).toEqual(filteredThenTiled.data);
  });

  it('refuses a level that does not tile in whole blocks', () => {
    expect(() => tileLevel('bc1', { width: 6, height: 8, data: new Uint8Array(32) }, 2)).toThrow(RangeError);
  });
});

describe('the synthetic variant', () => {
  it('wraps every main of the lab’s shader and composes into one program with one main', () => {
    const synthetic = syntheticFragment(CUBE_FRAGMENT);
    const composed = composeShader({
      name: synthetic.name,
      source: synthetic.source,
      chunks: CHUNKS,
      defines: { DIFFUSE: true, NORMAL_MAP: true, SYNTHETIC_ITERATIONS: 64 },
    });
    expect(composed.code).toContain('#define SYNTHETIC_ITERATIONS 64');
    expect(composed.code.match(/\bvoid\s+main\s*\(/g)).toHaveLength(1);
    expect(composed.code.match(/^void labMain\(\)/gm)!.length).toBe(CUBE_FRAGMENT.source.match(/^void main\(\)/gm)!.length);
    expect(composed.code).toMatch(/labMain\(\);\s*fragColor\.rgb \+= 1e-7 \* syntheticWork\(v_uv\);/);
    expect(() => syntheticFragment({ name: 'x.frag', source: 'void notMain() {}' })).toThrow(/no main/);
  });
});

describe('the figures in words', () => {
  it('writes intervals, and "no measurable difference" where one contains 1, with the language’s decimals', () => {
    expect(costText('en').interval({ value: 1.234, low: 1.18, high: 1.29 })).toBe('× 1.23 (1.18–1.29)');
    expect(costText('es').interval({ value: 1.234, low: 1.18, high: 1.29 })).toBe('× 1,23 (1,18–1,29)');
    expect(costText('en').interval({ value: 1.01, low: 0.97, high: 1.04 })).toBe('no measurable difference (0.97–1.04)');
    expect(costText('es').interval({ value: 1.01, low: 0.97, high: 1.04 })).toBe('sin diferencia medible (0,97–1,04)');
    // A bound that would read 1.00 gets a third decimal, so the side of 1 it lies on shows.
    expect(costText('en').interval({ value: 1.1, low: 1.0004, high: 1.11 })).toBe('× 1.100 (1.000–1.110)');
    expect(costText('en').interval({ value: 1.1, low: 1.004, high: 1.11 })).toBe('× 1.100 (1.004–1.110)');
    expect(costText('en').ratio({ probe: REFERENCE_PROBE, nsPerFragment: null, ratio: null, verdict: 'reference' }, false)).toBe(
      'the reference’s own program',
    );
  });

  it('says how the times were taken, and that a fallback timer is one', () => {
    const timing: TimingRun = {
      method: 'cpu-readback',
      size: 128,
      draws: 8,
      drawsAsked: 2,
      repeats: 15,
      seed: 1,
      fragmentsPerSample: 131072,
      textures: {},
      fixedShare: 0.012,
      constantShare: 0.05,
      wallMs: 1,
      probes: [],
    };
    const lines = harnessLines(timing, 'SwiftShader', 'en');
    expect(lines[0]).toMatch(/CPU’s clock until a one-pixel readPixels returns, as this browser offers no GPU timer/);
    expect(lines[0]).toContain('8 × 128² fragments per sample, 15 repeats');
    expect(lines[1]).toBe('The quads per sample were raised from 2 to 8 so that the fixed cost stays under 5 %.');
    expect(lines[2]).toContain('1.2 %');
    expect(harnessLines(timing, 'SwiftShader', 'es')[2]).toContain('1,2 %');
  });

  it('warns when the reference, timed again, came out different from itself', () => {
    const again = (low: number, high: number): ProbeResult => ({
      id: 'reference-again',
      kind: 'lab',
      format: 'rgba8',
      texture: 'rgba8',
      sampling: 'magnified',
      defines: {},
      reference: REFERENCE_PROBE,
      samplesMs: [],
      fragments: 1,
      grossNsPerFragment: 1,
      nsPerFragment: null,
      ratio: { value: (low + high) / 2, low, high },
    });
    const timing = (probe: ProbeResult): TimingRun => ({
      method: 'timer-query',
      size: 1,
      draws: 1,
      drawsAsked: 1,
      repeats: 1,
      seed: 1,
      fragmentsPerSample: 1,
      textures: {},
      fixedShare: 0,
      constantShare: 0,
      wallMs: 0,
      probes: [probe],
    });
    const warning = /came out different from itself/;
    expect(harnessLines(timing(again(0.97, 1.04)), 'x', 'en').some((line) => warning.test(line))).toBe(false);
    expect(harnessLines(timing(again(0.82, 0.99)), 'x', 'en').some((line) => warning.test(line))).toBe(true);
  });
});
