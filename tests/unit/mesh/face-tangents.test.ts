/**
 * The cube as the lesson builds it: 24 vertices, right-handed frames on every face (B = cross(N, T)
 * points where v grows), no NaN from a degenerate face, and the vertex layout the attributes
 * declare.
 */
import { describe, expect, it } from 'vitest';
import { createCube } from '../../../src/mesh/cube';
import { computeFaceFrames } from '../../../src/mesh/face-tangents';
import { interleave, VERTEX_ATTRIBUTES, VERTEX_FLOATS, VERTEX_STRIDE } from '../../../src/mesh/vertex-layout';

const EPS = 1e-6;
const vec = (a: Float32Array, i: number) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

// Analytic frames of the cube's faces, in the order src/mesh/cube.ts lists them.
const EXPECTED: Array<{ face: string; normal: number[]; tangent: number[] }> = [
  { face: '+Z', normal: [0, 0, 1], tangent: [1, 0, 0] },
  { face: '-Z', normal: [0, 0, -1], tangent: [-1, 0, 0] },
  { face: '+X', normal: [1, 0, 0], tangent: [0, 0, -1] },
  { face: '-X', normal: [-1, 0, 0], tangent: [0, 0, 1] },
  { face: '+Y', normal: [0, 1, 0], tangent: [1, 0, 0] },
  { face: '-Y', normal: [0, -1, 0], tangent: [1, 0, 0] },
];

describe('the cube as the lesson builds it', () => {
  const cube = createCube();
  const frames = computeFaceFrames(cube);

  it('has 24 vertices, 4 per face with none shared, and 36 indices', () => {
    expect(cube.positions.length).toBe(24 * 3);
    expect(cube.uvs.length).toBe(24 * 2);
    expect(cube.indices.length).toBe(36);
    for (let t = 0; t < 12; t++) {
      const face = Math.floor(cube.indices[3 * t] / 4);
      for (let k = 0; k < 3; k++) expect(Math.floor(cube.indices[3 * t + k] / 4)).toBe(face);
    }
  });

  it.each(EXPECTED.map((e, face) => ({ ...e, index: face })))(
    'face $face: N and T equal the analytic values',
    ({ index, normal, tangent }) => {
      for (let v = index * 4; v < index * 4 + 4; v++) {
        const n = vec(frames.normals, v);
        const t = vec(frames.tangents, v);
        n.forEach((c, i) => expect(Math.abs(c - normal[i])).toBeLessThanOrEqual(EPS));
        t.forEach((c, i) => expect(Math.abs(c - tangent[i])).toBeLessThanOrEqual(EPS));
        expect(Math.abs(dot(n, t))).toBeLessThanOrEqual(EPS);
        expect(Math.abs(Math.hypot(...n) - 1)).toBeLessThanOrEqual(EPS);
        expect(Math.abs(Math.hypot(...t) - 1)).toBeLessThanOrEqual(EPS);
      }
    },
  );

  it('B = cross(N, T) points where v grows on every face (right-handed UVs)', () => {
    for (let face = 0; face < 6; face++) {
      const v0 = face * 4;
      const p0 = vec(cube.positions, v0);
      const p3 = vec(cube.positions, v0 + 3); // UV (0,1): v grows from corner 0 to corner 3
      const along = p3.map((c, i) => (c - p0[i]) / 2);
      const b = cross(vec(frames.normals, v0), vec(frames.tangents, v0));
      b.forEach((c, i) => expect(Math.abs(c - along[i])).toBeLessThanOrEqual(EPS));
    }
  });

  it('never produces NaN for a face with degenerate UVs or no area', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
    const uvs = new Float32Array([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 1, 0, 1]);
    const { normals, tangents } = computeFaceFrames({ positions, uvs });
    for (const value of [...normals, ...tangents]) expect(Number.isFinite(value)).toBe(true);
    for (let v = 0; v < 8; v++) {
      expect(Math.abs(Math.hypot(...vec(tangents, v)) - 1)).toBeLessThanOrEqual(EPS);
      expect(Math.abs(dot(vec(normals, v), vec(tangents, v)))).toBeLessThanOrEqual(EPS);
    }
  });
});

describe('the vertex type', () => {
  it('interleaves position, uv, normal and tangent at the offsets the attributes declare', () => {
    const cube = createCube();
    const frames = computeFaceFrames(cube);
    const data = interleave({ positions: cube.positions, uvs: cube.uvs, ...frames });
    expect(data.length).toBe(24 * VERTEX_FLOATS);
    expect(VERTEX_STRIDE).toBe(44);
    const v = 13;
    const at = (name: string, size: number) => {
      const a = VERTEX_ATTRIBUTES.find((x) => x.name === name)!;
      expect(a.size).toBe(size);
      return Array.from(data.subarray(v * VERTEX_FLOATS + a.offset / 4, v * VERTEX_FLOATS + a.offset / 4 + size));
    };
    expect(at('a_position', 3)).toEqual(Array.from(cube.positions.subarray(3 * v, 3 * v + 3)));
    expect(at('a_uv', 2)).toEqual(Array.from(cube.uvs.subarray(2 * v, 2 * v + 2)));
    expect(at('a_normal', 3)).toEqual(Array.from(frames.normals.subarray(3 * v, 3 * v + 3)));
    expect(at('a_tangent', 3)).toEqual(Array.from(frames.tangents.subarray(3 * v, 3 * v + 3)));
  });
});
