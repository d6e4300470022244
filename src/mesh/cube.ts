/**
 * The lesson's cube: 6 faces × 4 vertices, no vertex shared between faces, 36 indices.
 *
 * Each face lists its corners counter-clockwise seen from outside, with UVs (0,0) (1,0) (1,1)
 * (0,1), so u runs along the first edge and v along the last: right-handed UVs on every face,
 * which is what the lesson's B = cross(N, T) assumes.
 */
import { mat4 } from 'gl-matrix';

export interface Cube {
  /** 24 × vec3. */
  positions: Float32Array;
  /** 24 × vec2. */
  uvs: Float32Array;
  /** 36 indices, two triangles per face: (0,1,2) and (0,2,3) of each quad. */
  indices: Uint16Array;
}

/** Corners of each face, counter-clockwise from outside, starting at the UV (0,0) corner. */
const FACES: ReadonlyArray<ReadonlyArray<readonly [number, number, number]>> = [
  [
    [-1, -1, 1],
    [1, -1, 1],
    [1, 1, 1],
    [-1, 1, 1],
  ], //     +Z (front)
  [
    [1, -1, -1],
    [-1, -1, -1],
    [-1, 1, -1],
    [1, 1, -1],
  ], // −Z (back)
  [
    [1, -1, 1],
    [1, -1, -1],
    [1, 1, -1],
    [1, 1, 1],
  ], //     +X (right)
  [
    [-1, -1, -1],
    [-1, -1, 1],
    [-1, 1, 1],
    [-1, 1, -1],
  ], // −X (left)
  [
    [-1, 1, 1],
    [1, 1, 1],
    [1, 1, -1],
    [-1, 1, -1],
  ], //     +Y (top)
  [
    [-1, -1, -1],
    [1, -1, -1],
    [1, -1, 1],
    [-1, -1, 1],
  ], // −Y (bottom)
];
const QUAD_UVS = [
  [0, 0],
  [1, 0],
  [1, 1],
  [0, 1],
] as const;

/** A cube of half-size `halfSize`, centred on the origin. */
export function createCube(halfSize = 1): Cube {
  const positions = new Float32Array(24 * 3);
  const uvs = new Float32Array(24 * 2);
  const indices = new Uint16Array(36);
  FACES.forEach((corners, face) => {
    corners.forEach((corner, k) => {
      const vertex = face * 4 + k;
      positions.set(
        corner.map((c) => c * halfSize),
        vertex * 3,
      );
      uvs.set(QUAD_UVS[k], vertex * 2);
    });
    const first = face * 4;
    indices.set([first, first + 1, first + 2, first, first + 2, first + 3], face * 6);
  });
  return { positions, uvs, indices };
}

/**
 * A non-uniform scale after a rotation: the faces become parallelograms, so a tangent carried by
 * the model matrix is no longer perpendicular to a normal carried by its inverse transpose.
 * (A scale along the cube's own axes would keep them perpendicular and teach nothing.)
 */
export function scaledCubeModel(out: mat4, at: [number, number, number], size = 0.5): mat4 {
  mat4.fromTranslation(out, at);
  mat4.scale(out, out, [1.1, 0.35, 0.55]);
  mat4.rotateY(out, out, Math.PI / 5);
  mat4.rotateX(out, out, -Math.PI / 7);
  return mat4.scale(out, out, [size, size, size]);
}
