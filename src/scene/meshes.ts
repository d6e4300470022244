/**
 * What a scene can draw: the lesson's cube (its own per-face tangents), a sphere and a torus
 * knot (three.js geometries as data, tangents from generateTangents; three is imported only when
 * one of them is asked for), and the hard cases, each an object with its own model matrix.
 */
import { mat3, mat4 } from 'gl-matrix';
import { createCube } from '../mesh/cube';
import { computeFaceFrames } from '../mesh/face-tangents';
import type { Geometry } from '../mesh/geometry';
import { generateTangents, type Mesh } from '../mesh/tangents';
import { GENERAL_LAYOUT, LESSON_LAYOUT, interleave, interleaveGeneral } from '../mesh/vertex-layout';

export type { Geometry } from '../mesh/geometry';

export type MeshName = 'cube' | 'scaled-cube' | 'sphere' | 'torus-knot' | 'hard-cases';
export const MESH_NAMES: readonly MeshName[] = ['cube', 'scaled-cube', 'sphere', 'torus-knot', 'hard-cases'];

export interface DrawItem {
  label: string;
  geometry: Geometry;
  model: mat4;
}

function general(mesh: Mesh): Geometry {
  const out = generateTangents(mesh);
  return { vertices: interleaveGeneral(out), layout: GENERAL_LAYOUT, indices: out.indices, frames: out };
}

/** The lesson's cube, exactly as the lesson builds it. */
export function lessonCube(): Geometry {
  const cube = createCube();
  const frames = computeFaceFrames(cube);
  const tangents = new Float32Array(24 * 4);
  for (let v = 0; v < 24; v++) tangents.set([...frames.tangents.subarray(3 * v, 3 * v + 3), 1], 4 * v);
  return {
    vertices: interleave({ positions: cube.positions, uvs: cube.uvs, ...frames }),
    layout: LESSON_LAYOUT,
    indices: cube.indices,
    frames: { positions: cube.positions, normals: frames.normals, tangents, indices: Uint32Array.from(cube.indices) },
  };
}

/** A cube as a general mesh, its positions scaled by `scale` (for the 1e−6 and 1e6 cases). */
function scaledCube(scale: number): Geometry {
  const cube = createCube(scale);
  const frames = computeFaceFrames(cube);
  return general({ positions: cube.positions, normals: frames.normals, uvs: cube.uvs, indices: Uint32Array.from(cube.indices) });
}

const quad = (positions: number[], uvs: number[]): Mesh => ({
  positions: new Float32Array(positions),
  normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]),
  uvs: new Float32Array(uvs),
  indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
});

/** Two quads, the right one the mirror image of the left in x, its u mirrored too. */
export function mirrorTwins(): Mesh {
  const left = [-2, -1, 0, 0, -1, 0, 0, 1, 0, -2, 1, 0];
  const right = [2, -1, 0, 0, -1, 0, 0, 1, 0, 2, 1, 0];
  return {
    positions: new Float32Array([...left, ...right]),
    normals: new Float32Array(Array.from({ length: 8 }, () => [0, 0, 1]).flat()),
    // Left: u grows to the right. Right: u grows to the left (mirrored), so the texture meets itself at x = 0.
    uvs: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1]),
    // Both counter-clockwise from the front: the right quad's corners listed mirrored.
    indices: new Uint32Array([0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6]),
  };
}

/** The mirror twins as a mesh the renderer draws (tangents with their handedness sign). */
export function mirroredQuads(): Geometry {
  return general(mirrorTwins());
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

export const HARD_CASE_POSITIONS: Readonly<Record<string, [number, number, number]>> = {
  'degenerate UVs': [-3, 1.6, 0],
  'zero-area triangle': [0, 1.6, 0],
  'mirrored UVs': [3, 1.6, 0],
  'non-uniform scale': [-3, -1.6, 0],
  'positions at 1e-6': [0, -1.6, 0],
  'positions at 1e6': [3, -1.6, 0],
};

export function hardCases(): DrawItem[] {
  const at = (label: string, scale = 1) => mat4.scale(mat4.create(), mat4.fromTranslation(mat4.create(), HARD_CASE_POSITIONS[label]), [scale, scale, scale]);
  return [
    { label: 'degenerate UVs', geometry: general(quad([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0], [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5])), model: at('degenerate UVs') },
    {
      label: 'zero-area triangle',
      // The second triangle's corners lie on one line: no area, no normal, no tangent of its own.
      geometry: general({
        positions: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, 0, 0, 0, 0.5, 0.5, 0]),
        normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0]),
        uvs: new Float32Array([0, 0, 1, 0, 1, 1, 0.5, 0.5, 0.75, 0.75]),
        indices: new Uint32Array([0, 1, 2, 0, 3, 4]),
      }),
      model: at('zero-area triangle'),
    },
    { label: 'mirrored UVs', geometry: general(mirrorTwins()), model: at('mirrored UVs', 0.6) },
    { label: 'non-uniform scale', geometry: scaledCube(1), model: scaledCubeModel(mat4.create(), HARD_CASE_POSITIONS['non-uniform scale']) },
    { label: 'positions at 1e-6', geometry: scaledCube(1e-6), model: at('positions at 1e-6', 0.7e6) },
    { label: 'positions at 1e6', geometry: scaledCube(1e6), model: at('positions at 1e6', 0.7e-6) },
  ];
}

async function threeMesh(name: 'sphere' | 'torus-knot'): Promise<Mesh> {
  const three = await import('three');
  const geometry = name === 'sphere' ? new three.SphereGeometry(1.4, 48, 24) : new three.TorusKnotGeometry(0.9, 0.3, 160, 20);
  return {
    positions: new Float32Array(geometry.attributes.position.array),
    normals: new Float32Array(geometry.attributes.normal.array),
    uvs: new Float32Array(geometry.attributes.uv.array),
    indices: Uint32Array.from(geometry.index!.array),
  };
}

/** The model matrix of the lesson's cube, plain or scaled (the cost measurement needs it too). */
export function cubeModel(name: 'cube' | 'scaled-cube'): mat4 {
  return name === 'cube' ? mat4.create() : scaledCubeModel(mat4.create(), [0, 0, 0], 1.6);
}

export async function meshItems(name: MeshName): Promise<DrawItem[]> {
  switch (name) {
    case 'cube': return [{ label: 'cube', geometry: lessonCube(), model: cubeModel('cube') }];
    case 'scaled-cube': return [{ label: 'cube, non-uniform scale', geometry: lessonCube(), model: cubeModel('scaled-cube') }];
    case 'sphere':
    case 'torus-knot': return [{ label: name, geometry: general(await threeMesh(name)), model: mat4.create() }];
    case 'hard-cases': return hardCases();
  }
}

/** The inverse transpose of the model's 3×3, or mat3(model) itself if it has no inverse. */
export function normalMatrixOf(out: mat3, model: mat4): mat3 {
  return mat3.normalFromMat4(out, model) ?? mat3.fromMat4(out, model);
}
