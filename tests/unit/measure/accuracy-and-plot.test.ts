/**
 * The accuracy measurement finds the angle a variant tilts the normal by, in the face's own frame;
 * the cost plot marks the Pareto front on a log scale with labels that never overlap.
 */
import { describe, expect, it } from 'vitest';
import { mat3, mat4, vec3 } from 'gl-matrix';
import {
  cubeSurface,
  inverseTranspose3,
  measureAccuracy,
  sphereSurface,
  sampleBilinear,
  type SourceMap,
} from '../../../src/measure/accuracy';
import { overlaps, placeLabels, type Box } from '../../../src/measure/label-placement';
import { costPlot, costPlotSVG, niceTicks, paretoFront, type CostPoint, type PlotText, type SvgNode } from '../../../src/measure/plot';
import { seededRandom } from '../../../src/measure/stats';

/** A 4×4 map of one normal everywhere. */
function flatMap(r: number, g: number, b: number): SourceMap {
  const rgba = new Uint8Array(64);
  for (let i = 0; i < 16; i++) rgba.set([r, g, b, 255], 4 * i);
  return { width: 4, height: 4, rgba };
}

describe('the accuracy measurement', () => {
  // One pixel on the +Z face (face code 1) at uv (0.5, 0.5), one on the +X face (code 4), one background.
  const gbuffer = { width: 3, height: 1, data: [0.5, 0.5, 1, 1, 0.25, 0.75, 4, 1, 0, 0, 0, 0] };
  const map = flatMap(128, 128, 255); // ≈ (0, 0, 1): the face normal itself
  const light: [number, number, number] = [0, 0, 1];
  const exact = (() => {
    const n = [(128 / 255) * 2 - 1, (128 / 255) * 2 - 1, 1];
    const l = Math.hypot(...n);
    // +Z face: T = +X, B = +Y, N = +Z. +X face: T = −Z, B = +Y, N = +X.
    return { z: [n[0] / l, n[1] / l, n[2] / l], x: [n[2] / l, n[1] / l, -n[0] / l] };
  })();

  it('finds zero error for a variant that shades exactly the reference normal', () => {
    const shaded = { width: 3, height: 1, data: [...exact.z, 1, ...exact.x, 0, 0, 0, 0, 0] };
    const result = measureAccuracy(gbuffer, shaded, map, light);
    expect(result.pixels).toBe(2);
    expect(result.meanAngle).toBeLessThan(1e-6);
    expect(result.maxAngle).toBeLessThan(1e-6);
  });

  it('finds the angle of a variant that tilts the normal', () => {
    const tilt = (3 * Math.PI) / 180;
    const off = [Math.sin(tilt), 0, Math.cos(tilt)]; // 3° from +Z, toward +X
    const result = measureAccuracy(gbuffer, { width: 3, height: 1, data: [...off, 1, ...exact.x, 0, 0, 0, 0, 0] }, map, light);
    expect(result.maxAngle).toBeGreaterThan(2.5);
    expect(result.maxAngle).toBeLessThan(3.5);
  });

  it('sees a normal that is too short in the diffuse error, not in the angle', () => {
    const onlyZ = { width: 1, height: 1, data: gbuffer.data.slice(0, 4) };
    const result = measureAccuracy(onlyZ, { width: 1, height: 1, data: [...exact.z.map((c) => 0.9 * c), 1] }, map, light);
    expect(result.maxAngle).toBeLessThan(1e-6);
    expect(result.maxDiffuseError).toBeCloseTo(0.1 * exact.z[2], 6);
  });

  it('under a non-uniform scale measures against the deformed face’s own orthonormal frame', () => {
    const tilted = flatMap(200, 128, 200); // a normal well off the face normal, toward +T
    const n = [(200 / 255) * 2 - 1, (128 / 255) * 2 - 1, (200 / 255) * 2 - 1];
    const model = mat4.create();
    mat4.scale(model, model, [2, 0.5, 1]);
    mat4.rotateY(model, model, 0.7); // rotate, then scale: the +Z face becomes a parallelogram
    // Independently, with gl-matrix: N through the normal matrix; T (+X on the +Z face) through
    // the model with its N part removed; B = N × T.
    const N = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), [0, 0, 1], mat3.normalFromMat4(mat3.create(), model)));
    const along = vec3.transformMat3(vec3.create(), [1, 0, 0], mat3.fromMat4(mat3.create(), model));
    const T = vec3.normalize(vec3.create(), vec3.scaleAndAdd(vec3.create(), along, N, -vec3.dot(N, along)));
    const B = vec3.cross(vec3.create(), N, T);
    const length = Math.hypot(...n);
    const exact = [0, 1, 2].map((c) => (T[c] * n[0] + B[c] * n[1] + N[c] * n[2]) / length);
    // The lesson's mat3(model) for N as well: off the surface normal.
    const lessonN = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), [0, 0, 1], mat3.fromMat4(mat3.create(), model)));
    const onlyZ = { width: 1, height: 1, data: gbuffer.data.slice(0, 4) };
    const surface = cubeSurface(model);
    expect(measureAccuracy(onlyZ, { width: 1, height: 1, data: [...exact, 1] }, tilted, light, surface).maxAngle).toBeLessThan(1e-4);
    const skew = measureAccuracy(
      onlyZ,
      { width: 1, height: 1, data: [...lessonN, 1] },
      { ...tilted, rgba: flatMap(128, 128, 255).rgba },
      light,
      surface,
    );
    const expected = (Math.acos(Math.min(1, vec3.dot(lessonN, N))) * 180) / Math.PI;
    expect(expected).toBeGreaterThan(5); // the case is one where the lesson's way is visibly wrong
    expect(skew.maxAngle).toBeCloseTo(expected, 0); // within ½° (the flat map is 128/255, not exactly 0.5)
  });

  it('knows the smooth sphere’s frame at any uv: T along ∂P/∂u, B along ∂P/∂v, right-handed', () => {
    // three.js's SphereGeometry: P(u, v) = (−cos φ sin θ, cos θ, sin φ sin θ), φ = 2πu, θ = π(1 − v).
    const P = (u: number, v: number) => {
      const phi = 2 * Math.PI * u,
        theta = Math.PI * (1 - v);
      return [-Math.cos(phi) * Math.sin(theta), Math.cos(theta), Math.sin(phi) * Math.sin(theta)];
    };
    const unit = (a: number[]) => a.map((c) => c / Math.hypot(...a));
    const dot = (a: number[], b: number[]) => a.reduce((sum, c, i) => sum + c * b[i], 0);
    const surface = sphereSurface();
    for (const [u, v] of [
      [0.1, 0.3],
      [0.37, 0.5],
      [0.8, 0.9],
      [0.55, 0.05],
    ]) {
      const { t, b, n } = surface.frameAt(u, v, 0)!;
      const h = 1e-6;
      const du = unit(P(u + h, v).map((c, i) => c - P(u - h, v)[i]));
      const dv = unit(P(u, v + h).map((c, i) => c - P(u, v - h)[i]));
      expect(dot(t, du)).toBeCloseTo(1, 8);
      expect(dot(b, dv)).toBeCloseTo(1, 8);
      expect(dot(n, P(u, v))).toBeCloseTo(1, 12);
      const nxt = [n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]];
      expect(dot(nxt, b)).toBeCloseTo(1, 12);
    }
  });

  it('computes the inverse transpose as gl-matrix does, within float32', () => {
    const model = mat4.create();
    mat4.fromTranslation(model, [3, -2, 1]);
    mat4.scale(model, model, [1.1, 0.35, 0.55]);
    mat4.rotateY(model, model, 0.6);
    mat4.rotateX(model, model, -0.45);
    const ours = inverseTranspose3(model); // row-major
    const theirs = mat3.normalFromMat4(mat3.create(), model); // column-major
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(ours[3 * r + c]).toBeCloseTo(theirs[3 * c + r], 5);
    expect(() => inverseTranspose3(mat4.fromScaling(mat4.create(), [1, 0, 1]))).toThrow(RangeError);
  });

  it('samples bilinearly between texel centres, wrapping at the edges', () => {
    const rgba = new Uint8Array(16);
    rgba.set([255, 0, 0, 255], 0); // top-left texel of a 2×2 map: x = +1
    rgba.set([0, 0, 0, 255], 4);
    rgba.set([0, 0, 0, 255], 8);
    rgba.set([0, 0, 0, 255], 12);
    const out = [0, 0, 0];
    sampleBilinear({ width: 2, height: 2, rgba }, 0.25, 0.75, out); // the centre of the top-left texel (v up)
    expect(out[0]).toBeCloseTo(1, 10);
    sampleBilinear({ width: 2, height: 2, rgba }, 0.5, 0.75, out); // halfway to its neighbour
    expect(out[0]).toBeCloseTo(0, 10);
    sampleBilinear({ width: 2, height: 2, rgba }, 1.25, 1.75, out); // REPEAT
    expect(out[0]).toBeCloseTo(1, 10);
  });
});

const box = (l: { box: Box }) => l.box;

describe('the label placement', () => {
  const bounds: Box = { x: 0, y: 0, width: 400, height: 300 };

  /** Points from a seeded generator, some in tight clusters (as shader choices at one error are). */
  function cloud(seed: number, count: number) {
    const random = seededRandom(seed);
    return Array.from({ length: count }, (_, i) => {
      const cluster = i % 3 === 0;
      const x = cluster ? 200 + random() * 6 : 20 + random() * 360;
      const y = cluster ? 150 + random() * 6 : 20 + random() * 260;
      return { id: `p${i}`, anchor: { x, y }, width: 40 + Math.floor(random() * 80), height: 14 };
    });
  }

  const markers = (requests: ReturnType<typeof cloud>) =>
    requests.map((r) => ({ x: r.anchor.x - 5, y: r.anchor.y - 5, width: 10, height: 10 }));

  it('never lets two labels overlap, nor a label cover a marker, nor leave the plot (unless sent to the overflow strip)', () => {
    for (let seed = 1; seed <= 25; seed++) {
      const requests = cloud(seed, 6 + (seed % 20));
      const obstacles = markers(requests);
      const placed = placeLabels(requests, { bounds, obstacles });
      expect(placed.map((l) => l.id)).toEqual(requests.map((r) => r.id));
      for (const [i, a] of placed.entries()) {
        expect(a.box.width).toBe(requests[i].width);
        for (const b of placed.slice(i + 1)) expect(overlaps(box(a), box(b))).toBe(false);
        for (const o of obstacles) expect(overlaps(box(a), o)).toBe(false);
        if (!a.overflow) {
          expect(a.box.x).toBeGreaterThanOrEqual(bounds.x);
          expect(a.box.y).toBeGreaterThanOrEqual(bounds.y);
          expect(a.box.x + a.box.width).toBeLessThanOrEqual(bounds.x + bounds.width);
          expect(a.box.y + a.box.height).toBeLessThanOrEqual(bounds.y + bounds.height);
        } else expect(a.box.y).toBeGreaterThanOrEqual(bounds.y + bounds.height);
      }
    }
  });

  it('puts a lone label right beside its point, and says when one had to go further', () => {
    const [alone] = placeLabels([{ id: 'a', anchor: { x: 100, y: 100 }, width: 50, height: 14 }], { bounds, obstacles: [], near: 7 });
    expect(alone.box).toEqual({ x: 107, y: 93, width: 50, height: 14 });
    expect(alone.leader).toBe(false);
    // Ten labels for one spot: none overlaps, the later ones lie further off with leader lines.
    const crowd = Array.from({ length: 10 }, (_, i) => ({ id: `c${i}`, anchor: { x: 200, y: 150 }, width: 90, height: 14 }));
    const placed = placeLabels(crowd, { bounds, obstacles: [] });
    for (const [i, a] of placed.entries()) for (const b of placed.slice(i + 1)) expect(overlaps(box(a), box(b))).toBe(false);
    expect(placed.some((l) => l.leader)).toBe(true);
  });

  it('sends what cannot fit to the overflow strip, in rows that do not overlap either', () => {
    const tiny: Box = { x: 0, y: 0, width: 100, height: 20 };
    const requests = Array.from({ length: 6 }, (_, i) => ({ id: `o${i}`, anchor: { x: 50, y: 10 }, width: 60, height: 14 }));
    const placed = placeLabels(requests, { bounds: tiny, obstacles: [] });
    expect(placed.filter((l) => l.overflow).length).toBeGreaterThanOrEqual(4);
    for (const [i, a] of placed.entries()) for (const b of placed.slice(i + 1)) expect(overlaps(box(a), box(b))).toBe(false);
  });

  it('gives the same answer for the same input', () => {
    const requests = cloud(7, 18);
    expect(placeLabels(requests, { bounds, obstacles: markers(requests) })).toEqual(
      placeLabels(requests, { bounds, obstacles: markers(requests) }),
    );
  });
});

describe('the cost plot', () => {
  const point = (id: string, time: number, error: number, extra: Partial<CostPoint> = {}): CostPoint => ({
    id,
    label: id,
    title: `${id}: ${error}°`,
    kind: 'shader',
    time,
    interval: { low: time - 0.05, high: time + 0.05 },
    hollow: false,
    error,
    ...extra,
  });
  const text: PlotText = {
    title: 't',
    xLabel: 'x',
    yLabel: 'y',
    shader: 'shader',
    texture: 'texture',
    same: 'same',
    front: 'front',
    zero: '0',
    reference: 'ref',
    errorTick: (v) => `1e${Math.round(Math.log10(v))}°`,
    timeTick: (v) => v.toFixed(2),
  };
  const points = [point('fast-bad', 0.9, 2), point('slow-good', 1.3, 0.1), point('dominated', 1.3, 2), point('middle', 1.1, 1)];

  /** Every element of a tree, depth first. */
  const all = (tree: SvgNode): SvgNode[] => [tree, ...(tree.children ?? []).flatMap(all)];
  const groups = (tree: SvgNode) => all(tree).filter((n) => n.point);
  const markerOf = (group: SvgNode) => group.children!.find((c) => c.tag === 'circle' || c.tag === 'rect')!;
  const yOf = (group: SvgNode) => Number(markerOf(group).attributes.cy ?? Number(markerOf(group).attributes.y) + 5);

  it('marks the Pareto front: nothing else is both faster and more accurate', () => {
    expect([...paretoFront(points)].sort()).toEqual(['fast-bad', 'middle', 'slow-good']);
  });

  it('puts the error on a log scale: each tenfold error one decade higher, however small', () => {
    const { tree } = costPlot([point('a', 1, 1e-5), point('b', 1, 1e-4), point('c', 1, 1e-2), point('d', 1, 10)], { text });
    const [a, b, c, d] = groups(tree).map(yOf);
    const decade = a - b;
    expect(decade).toBeGreaterThan(20); // ten-thousandths of a degree are as far apart as degrees
    expect(b - c).toBeCloseTo(2 * decade, 0);
    expect(c - d).toBeCloseTo(3 * decade, 0);
    // One gridline and tick per decade, 10⁻⁵ to 10¹.
    expect(
      all(tree)
        .filter((n) => n.tag === 'text' && /°$/.test(n.text ?? ''))
        .map((n) => n.text),
    ).toEqual(['1e-5°', '1e-4°', '1e-3°', '1e-2°', '1e-1°', '1e0°', '1e1°']);
  });

  it('gives an error of exactly 0 a place of its own, under the lowest decade, labelled', () => {
    const { tree } = costPlot([point('zero', 1, 0), point('small', 1, 1e-3), point('big', 1, 1)], { text });
    const [zero, small] = groups(tree).map(yOf);
    expect(zero).toBeGreaterThan(small + 10);
    expect(all(tree).some((n) => n.tag === 'text' && n.text === '0')).toBe(true);
  });

  it('tells the kinds apart by shape, draws each interval as an error bar, and hollows what is not measurable', () => {
    const { tree } = costPlot(
      [point('s', 1.2, 1), point('t', 0.8, 0.5, { kind: 'texture', hollow: true }), point('r', 1, 0.01, { interval: null })],
      { text },
    );
    const [s, tex, r] = groups(tree);
    expect(markerOf(s).tag).toBe('circle');
    expect(markerOf(tex).tag).toBe('rect');
    expect(markerOf(tex).attributes.fill).not.toBe(markerOf(s).attributes.fill); // hollow: the background's colour
    expect(s.children!.filter((c) => c.attributes.class === 'interval')).toHaveLength(1);
    expect(r.children!.filter((c) => c.attributes.class === 'interval')).toHaveLength(0);
    // The bar spans the interval: from x(1.15) to x(1.25).
    const bar = s.children!.find((c) => c.attributes.class === 'interval')!.attributes.d;
    const x0 = Number(/^M([\d.]+),/.exec(bar)![1]),
      x1 = Number(/H([\d.]+)/.exec(bar)![1]);
    const m = markerOf(s);
    expect((x0 + x1) / 2).toBeCloseTo(Number(m.attributes.cx), 0); // centred on the point: 1.2 ± 0.05
    expect(x1 - x0).toBeGreaterThan(5);
  });

  it('places every label clear of the others and of every marker', () => {
    // Eighteen choices as a measurement gives them: several at one error, several at one time.
    const many = Array.from({ length: 18 }, (_, i) =>
      point(`choice number ${i}`, 1 + 0.01 * (i % 4), i < 6 ? 1e-5 * (1 + i) : 0.5 + 0.01 * i),
    );
    const plot = costPlot(many, { text });
    for (const [i, a] of plot.labels.entries()) for (const b of plot.labels.slice(i + 1)) expect(overlaps(a.box, b.box)).toBe(false);
    const markers = groups(plot.tree)
      .map(markerOf)
      .map((m) =>
        m.tag === 'circle'
          ? { x: Number(m.attributes.cx) - 5, y: Number(m.attributes.cy) - 5, width: 10, height: 10 }
          : { x: Number(m.attributes.x), y: Number(m.attributes.y), width: 10, height: 10 },
      );
    for (const label of plot.labels) for (const m of markers) expect(overlaps(label.box, m)).toBe(false);
    expect(plot.height).toBeGreaterThanOrEqual(Math.max(...plot.labels.map((l) => l.box.y + l.box.height)));
  });

  it('draws every point, labels as text, and escapes them', () => {
    const svg = costPlotSVG([...points, point('<x>', 1.5, 1.5, { label: '<script>' })], { text });
    expect(svg.startsWith('<svg')).toBe(true);
    expect(svg.match(/<circle/g)!.length).toBeGreaterThanOrEqual(5);
    expect(svg).not.toContain('<script>');
    expect(svg).toContain('&#60;script&#62;');
  });
});

describe('nice ticks', () => {
  it('steps by 1, 2 or 5 times a power of ten and covers the range', () => {
    expect(niceTicks(0.83, 1.42)).toEqual([1, 1.2, 1.4]);
    expect(niceTicks(0.91, 1.12)).toEqual([0.95, 1, 1.05, 1.1]);
    expect(niceTicks(0.5, 5.2)).toEqual([1, 2, 3, 4, 5]);
  });
});
