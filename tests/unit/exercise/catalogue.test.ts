/**
 * The exercises and their known mistakes, held to the shaders: every starter is a real starting
 * point (TODOs, the same uniforms as the solution, no loop the guard refuses), every mistake is
 * an edit the solution really allows, and every mistake has its words in both languages.
 */
import { describe, expect, it } from 'vitest';
import { TABLE } from '../../../src/i18n/sections';
import { STEPS } from '../../../src/lesson/steps';
import { mistakesOf, mistakeText, MistakeEditError, stepsWithMistakes } from '../../../src/exercise/mistakes';
import { EXERCISES, exerciseFor, modeFromQuery, originalTemplate, originalText, storageKey } from '../../../src/exercise/starters';
import { shaderText } from '../../../src/lesson/shader-text';
import { planPasses, DEFAULT_EFFECTS } from '../../../src/scene/scene';
import { composeShader } from '../../../src/shader/compose';
import { CHUNKS } from '../../../src/shader/lesson-shaders';
import { findLoopProblems } from '../../../src/shader/loop-guard';
import { activeLines, declaredUniforms } from '../../../src/shader/uniforms';

/** The defines each of the step's passes compiles the text with (both maps for step 6). */
function definesOf(stepId: string): Array<Record<string, boolean>> {
  const step = STEPS.find((s) => s.id === stepId)!;
  const formats = [step.maps.left, ...(step.maps.right ? [step.maps.right] : [])];
  return formats.map(
    (left) => planPasses({ effects: { ...DEFAULT_EFFECTS, ...step.effects }, maps: { left, right: null, divider: 0.5 } })[0].defines,
  );
}

describe('the exercises', () => {
  it('cover every lesson step but the free lab, in the lesson’s order, the solution being the step’s own shader', () => {
    expect(EXERCISES.map((e) => e.step.id)).toEqual(STEPS.filter((s) => s.id !== 'workbench').map((s) => s.id));
    for (const exercise of EXERCISES) expect(exercise.solution).toBe(exercise.step.shader);
    expect(exerciseFor({ id: 'workbench' })).toBeNull();
  });

  it('give each step a starter with TODOs that differs from the solution and declares what the solution declares', () => {
    for (const exercise of EXERCISES) {
      expect(shaderText(exercise.starter, 'en'), exercise.step.id).toMatch(/\/\/ TODO/);
      expect(shaderText(exercise.starter, 'es'), exercise.step.id).toMatch(/\/\/ TODO/);
      expect(exercise.starter).not.toBe(exercise.solution);
      expect(exercise.starter).not.toMatch(/SHOW_MISTAKE/); // the worked example's toggle belongs to the worked example
      for (const defines of definesOf(exercise.step.id)) {
        const starter = composeShader({ name: 'starter', source: exercise.starter, chunks: CHUNKS, defines });
        const solution = composeShader({ name: 'solution', source: exercise.solution, chunks: CHUNKS, defines });
        expect([...declaredUniforms(starter.code)].sort(), exercise.step.id).toEqual([...declaredUniforms(solution.code)].sort());
        expect(findLoopProblems(starter.code)).toEqual([]);
      }
    }
  });

  it('know the mode a link asks for, and nothing else', () => {
    expect(modeFromQuery('?step=tbn&mode=exercise')).toBe('exercise');
    expect(modeFromQuery('?mode=solution')).toBe('solution');
    expect(modeFromQuery('?mode=cheat')).toBeNull();
    expect(modeFromQuery('')).toBeNull();
    expect(modeFromQuery(`?mode=exercise&x=${'a'.repeat(3000)}`)).toBeNull();
  });

  it('keep the student’s text per step and mode, the worked example under the key it always had', () => {
    const tbn = STEPS.find((s) => s.id === 'tbn')!;
    const lab = STEPS.find((s) => s.id === 'workbench')!;
    expect(storageKey(tbn, 'solution')).toBe('tbn');
    expect(storageKey(tbn, 'exercise')).toBe('tbn:exercise');
    expect(storageKey(lab, 'exercise')).toBe('workbench'); // no exercise: one text
    for (const lang of ['es', 'en'] as const) {
      expect(originalText(tbn, 'exercise', lang)).toBe(shaderText(exerciseFor(tbn)!.starter, lang));
      expect(originalText(tbn, 'solution', lang)).toBe(shaderText(tbn.shader, lang));
      expect(originalText(lab, 'exercise', lang)).toBe(shaderText(lab.shader, lang));
    }
    expect(originalTemplate(tbn, 'exercise')).toBe(exerciseFor(tbn)!.starter);
    expect(originalTemplate(lab, 'exercise')).toBe(lab.shader);
  });
});

describe('the known mistakes', () => {
  it('are edits each solution allows: every text found exactly once, the result different from the solution and from each other', () => {
    expect(stepsWithMistakes().sort()).toEqual(EXERCISES.map((e) => e.step.id).sort());
    for (const exercise of EXERCISES) {
      const texts = mistakesOf(exercise.step.id).map((mistake) => mistakeText(exercise.solution, mistake));
      expect(texts.length, exercise.step.id).toBeGreaterThanOrEqual(3);
      for (const text of texts) {
        expect(text).not.toBe(exercise.solution);
        for (const defines of definesOf(exercise.step.id))
          expect(findLoopProblems(composeShader({ name: 'm', source: text, chunks: CHUNKS, defines }).code)).toEqual([]);
      }
      expect(new Set(texts).size).toBe(texts.length);
    }
  });

  it('change the lines the step compiles (not only a block its defines leave out)', () => {
    const kept = (text: string, defines: Record<string, boolean>) =>
      activeLines(composeShader({ name: 'f', source: text, chunks: CHUNKS, defines }).code, new Set(Object.keys(defines))).join('\n');
    for (const exercise of EXERCISES) {
      for (const mistake of mistakesOf(exercise.step.id)) {
        const text = mistakeText(exercise.solution, mistake);
        const differs = definesOf(exercise.step.id).some((defines) => kept(text, defines) !== kept(exercise.solution, defines));
        expect(differs, `${exercise.step.id}: ${mistake.id}`).toBe(true);
      }
    }
  });

  it('refuse an edit that does not apply, or applies twice', () => {
    expect(() => mistakeText('a b', { id: 'x', edits: [['c', 'd']] })).toThrow(MistakeEditError);
    expect(() => mistakeText('a a', { id: 'x', edits: [['a', 'b']] })).toThrow(MistakeEditError);
    expect(
      mistakeText('a b', {
        id: 'x',
        edits: [
          ['a', 'c'],
          ['b', 'd'],
        ],
      }),
    ).toBe('c d');
  });

  it('have a name and an explanation in Spanish and English', () => {
    const ids = new Set(EXERCISES.flatMap((e) => mistakesOf(e.step.id).map((m) => m.id)));
    for (const id of ids) {
      for (const part of ['name', 'why']) {
        const entry = TABLE[`exercise.mistake.${id}.${part}`];
        expect(entry, `${id}.${part}`).toBeDefined();
        expect(entry.es).not.toBe(entry.en);
      }
    }
  });
});
