/**
 * The meshes beyond the lesson's cube, as general meshes (tangents from generateTangents with
 * their handedness sign): the sphere and the torus knot (three.js geometries as data), the
 * mirror twins and the hard cases. Loaded with the first of them (`meshItems`), so the first
 * picture's code holds only the cube.
 */
import { mat4 } from 'gl-matrix';
import { createCube, scaledCubeModel } from './cube';
import { computeFaceFrames } from './face-tangents';
import type { Geometry } from './geometry';
import { generateTangents, type Mesh } from './tangents';
import { GENERAL_LAYOUT, interleaveGeneral } from './vertex-layout';
import type { DrawItem } from './scene-meshes';

export const HARD_CASE_POSITIONS: Readonly<Record<string, [number, number, number]>> = {
  'degenerate UVs': [-3, 1.6, 0],
  'zero-area triangle': [0, 1.6, 0],
  'mirrored UVs': [3, 1.6, 0],
  'non-uniform scale': [-3, -1.6, 0],
  'positions at 1e-6': [0, -1.6, 0],
  'positions at 1e6': [3, -1.6, 0],
};

function general(mesh: Mesh): Geometry {
  const out = generateTangents(mesh);
  return { vertices: interleaveGeneral(out), layout: GENERAL_LAYOUT, indices: out.indices, frames: out };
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

export function hardCases(): DrawItem[] {
  const at = (label: string, scale = 1) =>
    mat4.scale(mat4.create(), mat4.fromTranslation(mat4.create(), HARD_CASE_POSITIONS[label]), [scale, scale, scale]);
  return [
    {
      label: 'degenerate UVs',
      geometry: general(quad([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0], [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5])),
      model: at('degenerate UVs'),
    },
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
    {
      label: 'non-uniform scale',
      geometry: scaledCube(1),
      model: scaledCubeModel(mat4.create(), HARD_CASE_POSITIONS['non-uniform scale']),
    },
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

/** The draw items of a mesh other than the cube. */
export async function generalMeshItems(name: 'sphere' | 'torus-knot' | 'hard-cases'): Promise<DrawItem[]> {
  return name === 'hard-cases' ? hardCases() : [{ label: name, geometry: general(await threeMesh(name)), model: mat4.create() }];
}
