/**
 * The views that show a comparison, as data: the difference view's reference frame (planned
 * only when it means something), and each step's opening view in the link (written relative
 * to it, and what a link names winning over it, field by field).
 */
import { describe, expect, it } from 'vitest';
import { FREE_LAB } from '../../../src/exercise/resume';
import { openingOf, STEPS, stepById } from '../../../src/lesson/steps';
import { defaultScene, DEFAULT_EFFECTS, planDifference, planPasses, type Scene } from '../../../src/scene/scene';
import { fullScaleLevels } from '../../../src/ui/difference-legend';
import { formatLink, openedBy, parseViewQuery } from '../../../src/ui/url-state';

const scene = (change: Partial<Scene['effects']> = {}, maps: Partial<Scene['maps']> = {}): Scene => {
  const base = defaultScene();
  return { ...base, effects: { ...base.effects, ...change }, maps: { ...base.maps, ...maps } };
};

describe('the difference view', () => {
  it('plans no reference frame while it is off', () => {
    expect(planDifference(scene())).toBeNull();
  });

  it('plans one reference pass over the whole canvas: the same effects, the uncompressed map', () => {
    const on = scene({ differenceView: true, specular: true });
    const reference = planDifference(on)!;
    expect(reference).toHaveLength(1);
    expect(reference[0]).toMatchObject({ from: 0, to: 1, format: 'rgba8' });
    // The side shown with RGBA8 has exactly the reference's defines: the same program, so a zero difference.
    const withRgba8Left = planPasses(scene({ differenceView: true, specular: true }, { left: 'rgba8' }));
    expect(withRgba8Left[0].defines).toEqual(reference[0].defines);
    expect(reference[0].defines).toEqual({ DIFFUSE: true, SPECULAR: true, NORMAL_MAP: true });
  });

  it('means nothing without a normal map or over the angular-error view', () => {
    expect(planDifference(scene({ differenceView: true, normalMap: false }))).toBeNull();
    expect(planDifference(scene({ differenceView: true, errorView: true }))).toBeNull();
  });

  it('adds no define to the cube’s own passes', () => {
    expect(planPasses(scene({ differenceView: true }))).toEqual(planPasses(scene()));
  });

  it('full scale is the smallest difference that k takes to 255', () => {
    expect([4, 16, 64].map(fullScaleLevels)).toEqual([64, 16, 4]);
    for (const k of [4, 16, 64]) {
      expect(fullScaleLevels(k) * k).toBeGreaterThanOrEqual(255);
      expect((fullScaleLevels(k) - 1) * k).toBeLessThan(255);
    }
  });
});

describe('each step’s opening view in the link', () => {
  const link = (state: Scene, step: string) => formatLink({ ...state, step, language: 'en', opening: openingOf(stepById(step)!) });
  const opened = (query: string) => {
    const parsed = parseViewQuery(query);
    return openedBy(parsed, openingOf(stepById(parsed.step)!));
  };

  it('a step’s own opening view writes nothing but the step (the Free lab’s too: a link without one opens where its visitor left off)', () => {
    for (const step of STEPS) {
      const state = { ...defaultScene(), ...openingOf(step) };
      expect(link(state, step.id), step.id).toBe(`?step=${step.id}&lang=en`);
      expect(opened(link(state, step.id)), step.id).toEqual(openingOf(step));
    }
  });

  it('round-trips a change back to a default value (left out only where it equals the step’s)', () => {
    const step = stepById('z-stripped')!;
    // Back to the free lab's camera and light, on step 6 whose own are not those: still written.
    const state = { ...defaultScene(), ...openingOf(step), view: { ...defaultScene().view } };
    expect(opened(link(state, step.id)).view).toEqual(defaultScene().view);
    // On step 3 (one map), a right-hand map: both sides come back.
    const three = stepById('no-tbn')!;
    const split = { ...defaultScene(), ...openingOf(three), maps: { left: 'bc5' as const, right: 'bc1' as const, divider: 0.5 } };
    expect(opened(link(split, three.id)).maps).toEqual(split.maps);
    // The map, the highlight and the effects likewise.
    const other = {
      ...defaultScene(),
      ...openingOf(step),
      map: 'wavy' as const,
      shininess: 32,
      effects: { ...openingOf(step).effects, specular: false },
    };
    const back = opened(link(other, step.id));
    expect([back.map, back.shininess, back.effects]).toEqual(['wavy', 32, other.effects]);
  });

  it('what a link names wins over the step’s opening view, field by field', () => {
    const step = openingOf(stepById('z-stripped')!);
    const got = opened('?step=z-stripped&laz=-100&map=rock&fx=diffuse,normalMap&left=bc5');
    expect(got.view).toEqual({ ...step.view, lightAzimuth: -100 });
    expect(got.map).toBe('rock');
    expect(got.shininess).toBe(step.shininess);
    expect(got.effects).toEqual({ ...DEFAULT_EFFECTS, specular: false });
    expect(got.maps).toEqual({ ...step.maps, left: 'bc5' });
  });

  it('carries the difference view’s k, and refuses a k that is not offered', () => {
    expect(parseViewQuery('?dk=64').differenceScale).toBe(64);
    const bad = parseViewQuery('?dk=10');
    expect(bad.differenceScale).toBe(16);
    expect(bad.problems).toHaveLength(1);
    expect(link({ ...defaultScene(), differenceScale: 4 }, FREE_LAB)).toContain('dk=4');
  });
});
