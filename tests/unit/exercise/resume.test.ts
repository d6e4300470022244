/**
 * Where a visit opens (src/exercise/resume.ts): a named step exactly, else where the student left
 * off, else the first exercise not yet passed, else step 1; whatever the browser kept, checked
 * field by field, never keeps the page from opening.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { recordCheck, type Progress } from '../../../src/exercise/progress';
import { EXERCISES } from '../../../src/exercise/starters';
import { FIRST_STEP, FREE_LAB, parsePlace, serializePlace, whereToOpen, type Place } from '../../../src/exercise/resume';
import { STEPS } from '../../../src/lesson/steps';

const ids = STEPS.map((step) => step.id);
const exercises = EXERCISES.map((exercise) => exercise.step.id);
const at = Date.UTC(2026, 11, 1);
const open = (search: string, place: Place | null = null, progress: Progress = {}, hash = '') =>
  whereToOpen(search, hash, place, progress, ids, exercises);

describe('where a visit opens', () => {
  it('the lesson’s address, first visit: the lesson’s first step, the worked example', () => {
    expect(FIRST_STEP).toBe(STEPS[0].id);
    expect(open('')).toEqual({ step: 'colour', mode: null, from: 'first-step' });
    // Only the language (or the mode): still the lesson's address.
    expect(open('?lang=es').step).toBe('colour');
    expect(open('?lang=en&mode=exercise').step).toBe('colour');
  });

  it('a link that names a step or the Free lab opens exactly that, whatever is kept', () => {
    const place: Place = { step: 'tbn', mode: 'exercise' };
    for (const step of ids) expect(open(`?step=${step}&lang=en`, place)).toEqual({ step, mode: null, from: 'link' });
    expect(open('?step=workbench', place).step).toBe(FREE_LAB);
  });

  it('a returning student opens where they left off, in the mode they left', () => {
    expect(open('', { step: 'normalize', mode: 'exercise' })).toEqual({ step: 'normalize', mode: 'exercise', from: 'last-place' });
    expect(open('?lang=es', { step: FREE_LAB, mode: 'solution' }).step).toBe(FREE_LAB);
  });

  it('with checks recorded but no place kept: the first exercise not yet passed, else the Free lab', () => {
    let progress = recordCheck({}, 'colour', true, at);
    progress = recordCheck(progress, 'diffuse', false, at);
    expect(open('', null, progress)).toEqual({ step: 'diffuse', mode: 'exercise', from: 'progress' });
    const all = exercises.reduce<Progress>((p, id) => recordCheck(p, id, true, at), {});
    expect(open('', null, all)).toEqual({ step: FREE_LAB, mode: null, from: 'progress' });
  });

  it('a link without step= that names a view or carries a shader was the Free lab’s, and opens it', () => {
    expect(open('?lang=en&map=tiles&left=bc5', { step: 'tbn', mode: 'solution' }).step).toBe(FREE_LAB);
    expect(open('?yaw=30').step).toBe(FREE_LAB);
    expect(open('?lang=en', null, {}, '#src=abc').step).toBe(FREE_LAB);
  });

  it('a step the lesson does not know is like no step', () => {
    expect(open('?step=nonsense').step).toBe('colour');
    expect(open('?step=nonsense', { step: 'tbn', mode: 'solution' }).step).toBe('tbn');
  });
});

describe('the kept place, validated on read', () => {
  it('round-trips', () => {
    for (const step of ids)
      for (const mode of ['exercise', 'solution'] as const) expect(parsePlace(serializePlace({ step, mode }), ids)).toEqual({ step, mode });
  });

  it('drops what this lab did not write', () => {
    for (const raw of [
      null,
      '',
      '{',
      'null',
      '[]',
      '42',
      '"tbn"',
      '{"version":2,"step":"tbn","mode":"exercise"}',
      '{"version":1,"step":"nope","mode":"exercise"}',
      '{"version":1,"step":"tbn","mode":"teacher"}',
      '{"version":1,"step":"tbn"}',
      '{"version":1,"step":["tbn"],"mode":"exercise"}',
      `{"version":1,"step":"tbn","mode":"exercise","x":"${'a'.repeat(300)}"}`,
    ]) {
      expect(parsePlace(raw, ids), String(raw)).toBeNull();
    }
  });

  it('anything at all stored still opens a step of the lesson', () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string(),
          fc.json(),
          fc.record({ version: fc.constant(1), step: fc.string(), mode: fc.string() }).map((v) => JSON.stringify(v)),
        ),
        fc.string(),
        (raw, search) => {
          const where = open(search, parsePlace(raw, ids));
          expect(ids).toContain(where.step);
        },
      ),
      { numRuns: 2000 },
    );
  });
});
