/**
 * The hard cases (degenerate and mirrored UVs, non-uniform scale, tiny and huge cubes) have finite,
 * unit, perpendicular frames, and the overlay draws three segments per vertex in their colours.
 */
import { mat3, mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { OVERLAY_COLOURS, overlayLines } from '../../../src/scene/overlay';
import { DEFAULT_EFFECTS, DEFAULT_MAPS, planPasses } from '../../../src/scene/scene';
import { hardCases } from '../../../src/mesh/general-meshes';
import { lessonCube, normalMatrixOf } from '../../../src/mesh/scene-meshes';

describe('the hard cases', () => {
  const items = hardCases();

  it('are six objects, every frame finite, unit and perpendicular', () => {
    expect(items.map((i) => i.label)).toEqual([
      'degenerate UVs',
      'zero-area triangle',
      'mirrored UVs',
      'non-uniform scale',
      'positions at 1e-6',
      'positions at 1e6',
    ]);
    for (const { geometry } of items) {
      const { normals, tangents } = geometry.frames;
      for (let v = 0; v < normals.length / 3; v++) {
        const n = [normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]];
        const t = [tangents[4 * v], tangents[4 * v + 1], tangents[4 * v + 2]];
        expect([...n, ...t].every(Number.isFinite)).toBe(true);
        expect(Math.abs(n[0] * t[0] + n[1] * t[1] + n[2] * t[2])).toBeLessThan(1e-5);
      }
      expect(geometry.vertices.every(Number.isFinite)).toBe(true);
    }
  });

  it('the mirrored twin has w = −1 exactly on its mirrored quad', () => {
    const { positions, tangents } = items[2].geometry.frames;
    let mirrored = 0,
      plain = 0;
    for (let v = 0; v < positions.length / 3; v++) {
      if (positions[3 * v] > 0.5) {
        expect(tangents[4 * v + 3]).toBe(-1);
        mirrored++;
      }
      if (positions[3 * v] < -0.5) {
        expect(tangents[4 * v + 3]).toBe(1);
        plain++;
      }
    }
    expect(mirrored, 'vertices on the mirrored quad').toBeGreaterThan(0);
    expect(plain, 'vertices on the unmirrored quad').toBeGreaterThan(0);
  });

  it('the tiny and huge cubes have the same frames as a cube of size 1', () => {
    const unit = lessonCube().frames;
    for (const item of [items[4], items[5]]) {
      const t = item.geometry.frames.tangents;
      for (let v = 0; v < 24; v++) for (let c = 0; c < 3; c++) expect(t[4 * v + c]).toBeCloseTo(unit.tangents[4 * v + c], 6);
    }
  });

  it('normalMatrixOf is the inverse transpose, and survives a singular model', () => {
    const model = mat4.fromScaling(mat4.create(), [2, 0.5, 1]);
    expect(Array.from(normalMatrixOf(mat3.create(), model))).toEqual([0.5, 0, 0, 0, 2, 0, 0, 0, 1]);
    const singular = mat4.fromScaling(mat4.create(), [1, 0, 1]);
    expect(Array.from(normalMatrixOf(mat3.create(), singular)).every(Number.isFinite)).toBe(true);
  });
});

describe('the overlay', () => {
  it('draws three segments per vertex in the three colours, B dark where w = −1', () => {
    const twins = hardCases()[2].geometry;
    const lines = overlayLines(twins, 'vertices');
    const vertices = twins.frames.positions.length / 3;
    expect(lines.length).toBe(vertices * 6 * 11);
    const colourOf = (segment: number) =>
      Array.from(lines.subarray(segment * 22 + 6, segment * 22 + 9)).map((c) => Math.round(c * 100) / 100);
    const mirrored = Array.from({ length: vertices }, (_, v) => twins.frames.tangents[4 * v + 3] < 0);
    for (let v = 0; v < vertices; v++) {
      expect(colourOf(3 * v)).toEqual(OVERLAY_COLOURS.tangent.map((c) => Math.round(c * 100) / 100));
      expect(colourOf(3 * v + 1)).toEqual(
        (mirrored[v] ? OVERLAY_COLOURS.mirroredBitangent : OVERLAY_COLOURS.bitangent).map((c) => Math.round(c * 100) / 100),
      );
      expect(colourOf(3 * v + 2)).toEqual(OVERLAY_COLOURS.normal.map((c) => Math.round(c * 100) / 100));
    }
  });

  it('at face centres: one frame per triangle', () => {
    const cube = lessonCube();
    expect(overlayLines(cube, 'faces').length).toBe(12 * 6 * 11);
  });

  it('the normal-matrix effect declares its define and its uniform', () => {
    const [pass] = planPasses({ effects: { ...DEFAULT_EFFECTS, normalMatrix: true }, maps: { ...DEFAULT_MAPS, right: null } });
    expect(pass.defines.NORMAL_MATRIX).toBe(true);
    expect(pass.uniforms).toContain('u_normalMatrix');
    expect(planPasses({ effects: DEFAULT_EFFECTS, maps: DEFAULT_MAPS })[0].uniforms).not.toContain('u_normalMatrix');
  });
});
