/**
 * generateTangents agrees with the lesson's per-face formula on the cube and with MikkTSpace on
 * curved meshes, splits at mirrored UVs, and survives any input (property tests) with unit,
 * perpendicular frames.
 */
import fc from 'fast-check';
import { BufferGeometry, PlaneGeometry, SphereGeometry, TorusKnotGeometry } from 'three';
import * as MikkTSpace from 'three/examples/jsm/libs/mikktspace.module.js';
import { computeMikkTSpaceTangents } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { beforeAll, describe, expect, it } from 'vitest';
import { createCube } from '../../../src/mesh/cube';
import { computeFaceFrames } from '../../../src/mesh/face-tangents';
import { generateTangents, perpendicular, type Mesh, type TangentMesh } from '../../../src/mesh/tangents';

const UNIT = 1e-5; // |T| = 1 and T ⟂ N, after rounding to float32
const DEG = 180 / Math.PI;

function checkFrames(out: TangentMesh): void {
  const n = out.normals,
    t = out.tangents;
  for (let v = 0; v < n.length / 3; v++) {
    const [nx, ny, nz] = [n[3 * v], n[3 * v + 1], n[3 * v + 2]];
    const [tx, ty, tz, w] = [t[4 * v], t[4 * v + 1], t[4 * v + 2], t[4 * v + 3]];
    for (const x of [nx, ny, nz, tx, ty, tz, w]) expect(Number.isFinite(x)).toBe(true);
    expect(Math.abs(Math.hypot(tx, ty, tz) - 1)).toBeLessThan(UNIT);
    expect(Math.abs(Math.hypot(nx, ny, nz) - 1)).toBeLessThan(UNIT);
    expect(Math.abs(nx * tx + ny * ty + nz * tz)).toBeLessThan(UNIT);
    expect([-1, 1]).toContain(w);
  }
  for (const p of out.positions) expect(Number.isFinite(p)).toBe(true);
}

function fromThree(geometry: BufferGeometry): Mesh {
  return {
    positions: new Float32Array(geometry.attributes.position.array),
    normals: new Float32Array(geometry.attributes.normal.array),
    uvs: new Float32Array(geometry.attributes.uv.array),
    indices: geometry.index ? Uint32Array.from(geometry.index.array) : undefined,
  };
}

/** Per triangle corner, the angle between our tangent and MikkTSpace's, and whether w agrees. */
function compareWithMikk(geometry: BufferGeometry): { angles: number[]; signMismatches: number } {
  const ours = generateTangents(fromThree(geometry));
  // negateSign = false: the library's own convention, which is ours (three.js flips w for glTF's UVs).
  const mikk = computeMikkTSpaceTangents(geometry.index ? geometry.toNonIndexed() : geometry.clone(), MikkTSpace, false).attributes.tangent
    .array;
  const angles: number[] = [];
  let signMismatches = 0;
  for (let corner = 0; corner < ours.indices.length; corner++) {
    const v = ours.indices[corner];
    const a = [ours.tangents[4 * v], ours.tangents[4 * v + 1], ours.tangents[4 * v + 2]];
    const b = [mikk[4 * corner], mikk[4 * corner + 1], mikk[4 * corner + 2]];
    const dot = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / Math.hypot(b[0], b[1], b[2]);
    angles.push(Math.acos(Math.min(1, Math.max(-1, dot))) * DEG);
    if (Math.sign(ours.tangents[4 * v + 3]) !== Math.sign(mikk[4 * corner + 3])) signMismatches++;
  }
  return { angles, signMismatches };
}

const percentile = (xs: number[], p: number) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(p * xs.length))];

function mirroredPlane(): BufferGeometry {
  // A 8×8 plane whose right half mirrors the left half's u: a seam down the middle, as on a face mask.
  const plane = new PlaneGeometry(2, 2, 8, 8);
  const uv = plane.attributes.uv;
  const position = plane.attributes.position;
  for (let i = 0; i < uv.count; i++) {
    const x = position.getX(i);
    uv.setX(i, x <= 0 ? x + 1 : 1 - x);
  }
  return plane;
}

describe('generateTangents', () => {
  beforeAll(async () => {
    await MikkTSpace.ready;
  });

  it('agrees with the lesson’s per-face formula on the cube (±1e-6)', () => {
    const cube = createCube();
    const frames = computeFaceFrames(cube);
    const out = generateTangents({
      positions: cube.positions,
      normals: frames.normals,
      uvs: cube.uvs,
      indices: Uint32Array.from(cube.indices),
    });
    expect(out.positions.length).toBe(cube.positions.length); // nothing mirrored, nothing split
    for (let v = 0; v < 24; v++) {
      for (let c = 0; c < 3; c++) expect(Math.abs(out.tangents[4 * v + c] - frames.tangents[3 * v + c])).toBeLessThanOrEqual(1e-6);
      expect(out.tangents[4 * v + 3]).toBe(1);
    }
  });

  it('matches MikkTSpace per triangle corner on a sphere and a torus knot within 0.1°, with the same w', () => {
    // Measured: sphere (32×16) max 0.014°, torus knot (128×16) max 0.037°, p99 0.022°.
    for (const geometry of [new SphereGeometry(1, 32, 16), new TorusKnotGeometry(1, 0.3, 128, 16)]) {
      const { angles, signMismatches } = compareWithMikk(geometry);
      expect(percentile(angles, 0.5)).toBeLessThan(0.01);
      expect(Math.max(...angles)).toBeLessThan(0.1);
      expect(signMismatches).toBe(0);
    }
  });

  it('splits where mirrored UVs meet: w = −1 on the mirrored side, +1 on the other, as MikkTSpace says', () => {
    const plane = mirroredPlane();
    const out = generateTangents(fromThree(plane));
    expect(out.positions.length / 3).toBeGreaterThan(plane.attributes.position.count); // the seam's vertices were split
    for (let corner = 0; corner < out.indices.length; corner += 3) {
      const xs = [0, 1, 2].map((k) => out.positions[3 * out.indices[corner + k]]);
      const centre = (xs[0] + xs[1] + xs[2]) / 3;
      for (let k = 0; k < 3; k++) expect(out.tangents[4 * out.indices[corner + k] + 3]).toBe(centre > 0 ? -1 : 1);
    }
    checkFrames(out);
    const { angles, signMismatches } = compareWithMikk(plane);
    expect(signMismatches).toBe(0);
    expect(Math.max(...angles)).toBeLessThan(1e-3);
  });

  it('gives the documented fallback where no tangent exists: ⟂ N, unit, w = +1', () => {
    const out = generateTangents({
      positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
      normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]),
      uvs: new Float32Array([0.5, 0.5, 0.5, 0.5, 0.5, 0.5]),
    });
    checkFrames(out);
    expect(Array.from(out.tangents.subarray(0, 4))).toEqual([...perpendicular([0, 0, 1]), 1]);
  });

  it('survives NaN, Infinity, zero normals and indices past the end', () => {
    const out = generateTangents({
      positions: new Float32Array([NaN, 0, 0, Infinity, 1, 0, 0, 1e30, 0, 1, 1, 1]),
      normals: new Float32Array([0, 0, 0, NaN, 0, 1, 0, 0, 1, 0, 0, 0]),
      uvs: new Float32Array([0, 0, 1, NaN, 0, 1, 1, 1]),
      indices: new Uint32Array([0, 1, 2, 1, 3, 2, 2, 3, 99]),
    });
    checkFrames(out);
  });

  it('property: 10 000 random triangles, coordinates and UVs from 1e-20 to 1e20, degenerate ones included', () => {
    const magnitude = fc.integer({ min: -20, max: 20 }).map((e) => 10 ** e);
    const coordinate = fc.oneof(
      fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), magnitude).map(([x, m]) => x * m),
      fc.constantFrom(0, 1e-20, -1e20, 1e20),
    );
    const point = fc.tuple(coordinate, coordinate, coordinate);
    const uv = fc.tuple(coordinate, coordinate);
    const triangle = fc.oneof(
      fc.record({ p: fc.tuple(point, point, point), w: fc.tuple(uv, uv, uv), n: point }),
      // near-degenerate: a corner almost on the opposite edge, or UVs almost collinear
      fc.record({
        p: point.chain((a) => fc.tuple(fc.constant(a), point, fc.constant([a[0] * (1 + 1e-7), a[1], a[2]] as [number, number, number]))),
        w: fc.tuple(uv, uv, uv),
        n: point,
      }),
    );
    fc.assert(
      fc.property(triangle, ({ p, w, n }) => {
        const out = generateTangents({
          positions: new Float32Array(p.flat()),
          normals: new Float32Array([...n, ...n, ...n]),
          uvs: new Float32Array(w.flat()),
        });
        checkFrames(out);
      }),
      { numRuns: 10_000, seed: 20261213 },
    );
  });

  it('property: 500 random meshes of 2–40 triangles sharing vertices, mirrored and degenerate UVs included', () => {
    const mesh = fc.integer({ min: 3, max: 24 }).chain((vertices) =>
      fc.record({
        positions: fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: vertices * 3, maxLength: vertices * 3 }),
        normals: fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: vertices * 3, maxLength: vertices * 3 }),
        uvs: fc.array(fc.oneof(fc.double({ min: -4, max: 4, noNaN: true }), fc.constant(0)), {
          minLength: vertices * 2,
          maxLength: vertices * 2,
        }),
        indices: fc
          .array(fc.integer({ min: 0, max: vertices - 1 }), { minLength: 6, maxLength: 120 })
          .map((xs) => xs.slice(0, xs.length - (xs.length % 3))),
      }),
    );
    fc.assert(
      fc.property(mesh, (m) => {
        const out = generateTangents({
          positions: new Float32Array(m.positions),
          normals: new Float32Array(m.normals),
          uvs: new Float32Array(m.uvs),
          indices: new Uint32Array(m.indices),
        });
        checkFrames(out);
        expect(out.indices.length).toBe(m.indices.length);
        for (const i of out.indices) expect(i).toBeLessThan(out.positions.length / 3);
      }),
      { numRuns: 500, seed: 7 },
    );
  });
});
