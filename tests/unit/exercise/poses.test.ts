/**
 * The poses: every face of the cube seen, with the light on both of its sides; the axis lights
 * along the axes; the meshes and probes where the step needs them; the probe map's texels.
 */
import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { AXIS_LIGHTS, opposite, planPoses, PROBE_SIZE, probeNormalMap } from '../../../src/exercise/poses';
import { directionFromAngles } from '../../../src/scene/camera';

const FACES: Array<[number, number, number]> = [
  [1, 0, 0],
  [-1, 0, 0],
  [0, 1, 0],
  [0, -1, 0],
  [0, 0, 1],
  [0, 0, -1],
];
const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

describe('the poses of a check', () => {
  it('see every face of the cube, lit from in front (N·L > 0) and from behind (N·L < 0)', () => {
    for (const kind of ['unlit', 'lit', 'tbn'] as const) {
      const plan = planPoses(kind);
      for (const face of FACES) {
        const seenIn = plan.views
          .map((view, i) => ({ view, i }))
          .filter(({ view }) => {
            if (view.mesh !== 'cube') return false;
            const eye = vec3.scale(
              vec3.create(),
              directionFromAngles(vec3.create(), view.camera.yaw, view.camera.pitch),
              view.camera.distance,
            );
            // Seen when the eye is in front of the face's plane (the face at distance 1 from the centre).
            return dot(face, eye) > 1;
          });
        expect(seenIn.length, `${kind} ${face.join()}`).toBeGreaterThan(0);
        if (kind === 'unlit') continue;
        const signs = new Set(
          plan.poses
            .filter((p) => seenIn.some((s) => s.i === p.view) && p.axis === null)
            .map((p) => Math.sign(dot(face, directionFromAngles(vec3.create(), p.light.lightAzimuth, p.light.lightElevation)))),
        );
        expect([...signs].sort(), `${face.join()}`).toEqual([-1, 1]);
      }
    }
  });

  it('light the normal poses along ±X, ±Y, ±Z, over white, six per view of a lit step', () => {
    const expected = [
      [1, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
      [0, -1, 0],
      [0, 0, 1],
      [0, 0, -1],
    ];
    AXIS_LIGHTS.forEach((light, i) => {
      const d = directionFromAngles(vec3.create(), light.lightAzimuth, light.lightElevation);
      for (let c = 0; c < 3; c++) expect(d[c]).toBeCloseTo(expected[i][c], 12);
    });
    const plan = planPoses('lit');
    plan.views.forEach((_, v) => {
      const axes = plan.poses.filter((p) => p.view === v && p.axis !== null);
      expect(axes.map((p) => p.axis)).toEqual([0, 1, 2, 3, 4, 5]);
      expect(axes.every((p) => p.albedo === 'white')).toBe(true);
    });
    expect(planPoses('unlit').poses.every((p) => p.axis === null && p.albedo === 'texture')).toBe(true);
  });

  it('add the scaled cube for lit steps, the mirrored quads for TBN steps, every view per map, and probes where asked', () => {
    expect(planPoses('unlit').views.map((v) => v.mesh)).toEqual(['cube', 'cube']);
    expect(planPoses('lit').views.map((v) => v.mesh)).toEqual(['cube', 'cube', 'scaled-cube', 'scaled-cube']);
    expect(planPoses('tbn').views.map((v) => v.mesh)).toEqual(['cube', 'cube', 'scaled-cube', 'scaled-cube', 'mirrored']);
    const two = planPoses('tbn', { maps: 2, probes: [1] });
    expect(two.views.map((v) => `${v.map}:${v.mesh}${v.probe ? '+probe' : ''}`)).toEqual([
      '0:cube',
      '0:cube',
      '0:scaled-cube',
      '0:scaled-cube',
      '0:mirrored',
      '1:cube',
      '1:cube',
      '1:scaled-cube',
      '1:scaled-cube',
      '1:mirrored',
      '1:cube+probe',
    ]);
    expect(two.poses).toHaveLength(11 * 8);
    expect(opposite({ lightAzimuth: 170, lightElevation: -40 })).toEqual({ lightAzimuth: -10, lightElevation: 40 });
  });
});

describe('the probe map', () => {
  it('covers the square of (x, y), about a fifth outside the unit circle, with no blue', () => {
    const rgba = probeNormalMap();
    let outside = 0;
    const xs = new Set<number>();
    for (let i = 0; i < PROBE_SIZE * PROBE_SIZE; i++) {
      const x = (rgba[4 * i] / 255) * 2 - 1;
      const y = (rgba[4 * i + 1] / 255) * 2 - 1;
      xs.add(rgba[4 * i]);
      if (x * x + y * y > 1) outside++;
      expect(rgba[4 * i + 2]).toBe(0);
      expect(rgba[4 * i + 3]).toBe(255);
    }
    expect(xs.size).toBe(PROBE_SIZE);
    expect(outside / (PROBE_SIZE * PROBE_SIZE)).toBeGreaterThan(0.15);
    expect(outside / (PROBE_SIZE * PROBE_SIZE)).toBeLessThan(1 - Math.PI / 4 + 0.05);
  });
});
