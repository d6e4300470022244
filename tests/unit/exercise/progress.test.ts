/**
 * The progress record: what is stored may be anything, so every read is validated field by field
 * (seeded fuzzing included), and a pass, once made, stays.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseProgress, recordCheck, serializeProgress, stateOf, type Progress } from '../../../src/exercise/progress';

const IDS = ['colour', 'diffuse', 'tbn'];
const T = Date.UTC(2025, 4, 6, 10, 0, 0);

describe('the progress record', () => {
  it('keeps the first pass, counts every check and remembers the last verdict', () => {
    let p: Progress = {};
    p = recordCheck(p, 'tbn', false, T);
    expect(stateOf(p, 'tbn')).toBe('tried');
    p = recordCheck(p, 'tbn', true, T + 1000);
    p = recordCheck(p, 'tbn', false, T + 2000);
    expect(p.tbn).toEqual({ passedAt: T + 1000, checks: 3, lastCheckAt: T + 2000, lastPassed: false });
    expect(stateOf(p, 'tbn')).toBe('passed');
    expect(stateOf(p, 'colour')).toBe('untried');
  });

  it('reads back what it wrote', () => {
    const p = recordCheck(recordCheck({}, 'colour', true, T), 'diffuse', false, T + 5);
    expect(parseProgress(serializeProgress(p), IDS)).toEqual({ progress: p, problem: null });
    expect(parseProgress(null, IDS)).toEqual({ progress: {}, problem: null });
  });

  it('drops what is not its own: broken JSON, another version, too long a record', () => {
    for (const raw of [
      '{',
      'null',
      '[]',
      '"text"',
      '{"version":2,"steps":{}}',
      '{"version":1,"steps":[]}',
      `{"version":1,"steps":{},"x":"${'a'.repeat(20_000)}"}`,
    ]) {
      expect(parseProgress(raw, IDS), raw.slice(0, 40)).toEqual({ progress: {}, problem: 'unreadable' });
    }
  });

  it('drops, step by step, a record that is not what a check writes, and keeps the good ones', () => {
    const good = { passedAt: T, checks: 2, lastCheckAt: T + 10, lastPassed: true };
    const bad: unknown[] = [
      { ...good, checks: 0 },
      { ...good, checks: 1.5 },
      { ...good, checks: '2' },
      { ...good, passedAt: T + 20 }, // passed after the last check
      { ...good, passedAt: null }, // the last check passed, but never a pass
      { ...good, lastCheckAt: Number.NaN },
      { ...good, lastCheckAt: Date.UTC(1999, 0, 1) },
      { ...good, lastCheckAt: 1e300 },
      { ...good, lastPassed: 'yes' },
      null,
      [good],
    ];
    for (const record of bad) {
      const read = parseProgress(JSON.stringify({ version: 1, steps: { colour: good, tbn: record } }), IDS);
      expect(read.progress, JSON.stringify(record)).toEqual({ colour: good });
      expect(read.problem).toBe('partly');
    }
    const unknown = parseProgress(JSON.stringify({ version: 1, steps: { colour: good, 'not-a-step': good } }), IDS);
    expect(unknown).toEqual({ progress: { colour: good }, problem: 'partly' });
  });

  it('never throws and only ever gives valid records, whatever is stored (seeded)', () => {
    const record = fc.record(
      {
        passedAt: fc.oneof(fc.constant(null), fc.double(), fc.integer()),
        checks: fc.oneof(fc.integer(), fc.double(), fc.string()),
        lastCheckAt: fc.oneof(fc.double(), fc.integer({ min: T - 1e6, max: T + 1e6 })),
        lastPassed: fc.oneof(fc.boolean(), fc.string()),
      },
      { requiredKeys: [] },
    );
    const stored = fc.oneof(
      fc.string(),
      fc.json(),
      fc
        .record({
          version: fc.constantFrom(1, 2, '1'),
          steps: fc.dictionary(fc.constantFrom(...IDS, 'other', '__proto__'), fc.oneof(record, fc.anything())),
        })
        .map((v) => JSON.stringify(v)),
    );
    fc.assert(
      fc.property(stored, (raw) => {
        const { progress } = parseProgress(raw, IDS);
        for (const [id, r] of Object.entries(progress)) {
          expect(IDS).toContain(id);
          expect(Number.isInteger(r.checks) && r.checks >= 1).toBe(true);
          expect(Number.isFinite(r.lastCheckAt)).toBe(true);
          expect(r.passedAt === null || r.passedAt <= r.lastCheckAt).toBe(true);
          expect(typeof r.lastPassed).toBe('boolean');
        }
      }),
      { seed: 14, numRuns: 2000 },
    );
  });
});
