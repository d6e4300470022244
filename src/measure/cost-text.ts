/**
 * The cost measurement's figures as words, in a language (pure): what the page's panel and
 * `npm run bench` both write, from the table of texts (src/i18n/strings/cost.ts). Numbers go
 * through `num`, so Spanish gets its decimal comma.
 */
import { num, t, type Language } from '../i18n/i18n';
import type { CostPoint, PlotText } from './plot';
import type { CostResult, RowTime } from './run';
import type { Interval } from './stats';
import type { ProbeResult, TimingRun } from './timing';
import { variantLabel, variantShortLabel } from './variants';

export interface CostText {
  degrees(value: number, digits: number): string;
  percent(share: number, digits?: number): string;
  /** × 1.23 (1.18–1.29), or: no measurable difference (0.97–1.04). */
  interval(ratio: Interval | null): string;
  /** A row's time: its interval, or that it is the reference (or the reference's own program). */
  ratio(time: RowTime | null, isReference: boolean): string;
  ns(ns: Interval | null): string;
}

export function costText(lang?: Language): CostText {
  const text = {
    degrees: (value: number, digits: number) => t('unit.degrees', { value: num(value, digits, lang) }, lang),
    percent: (share: number, digits = 1) => t('cost.percent', { value: num(100 * share, digits, lang) }, lang),
    interval: (ratio: Interval | null) => {
      if (!ratio) return t('cost.time.unknown', undefined, lang);
      // Two decimals, or three where a bound would round to 1.00 and hide which side of 1 it lies.
      const digits = [ratio.low, ratio.high].some((v) => v !== 1 && Math.abs(v - 1) < 0.005) ? 3 : 2;
      const vars = { value: num(ratio.value, digits, lang), low: num(ratio.low, digits, lang), high: num(ratio.high, digits, lang) };
      return t(ratio.low <= 1 && ratio.high >= 1 ? 'cost.time.same' : 'cost.time.ratio', vars, lang);
    },
    ratio: (time: RowTime | null, isReference: boolean) => {
      if (!time) return t('cost.time.unknown', undefined, lang);
      if (time.verdict === 'reference') return t(isReference ? 'cost.time.reference' : 'cost.time.referenceProgram', undefined, lang);
      return text.interval(time.ratio);
    },
    ns: (ns: Interval | null) =>
      ns ? t('cost.ns', { value: num(ns.value, 1, lang), low: num(ns.low, 1, lang), high: num(ns.high, 1, lang) }, lang) : '—',
  };
  return text;
}

/** The plot's point of a row: x its time against the reference (magnified), y its mean error; null when untimed. */
export function pointOf(r: CostResult, lang?: Language): CostPoint | null {
  const time = r.time?.magnified;
  if (!time) return null;
  const isReferenceProgram = time.verdict === 'reference';
  if (!isReferenceProgram && !time.ratio) return null;
  const text = costText(lang);
  const short = variantShortLabel(r, lang);
  const title = t(
    'cost.plot.point',
    { short, choice: variantLabel(r, lang), error: text.degrees(r.accuracy.meanAngle, 4), time: text.ratio(time, r.id === 'reference') },
    lang,
  );
  return {
    id: r.id,
    label: short,
    title,
    kind: r.kind,
    time: isReferenceProgram ? 1 : time.ratio!.value,
    interval: time.ratio ? { low: time.ratio.low, high: time.ratio.high } : null,
    hollow: r.id !== 'reference' && (time.verdict === 'same' || isReferenceProgram),
    error: r.accuracy.meanAngle,
  };
}

const SUPERSCRIPTS: Readonly<Record<string, string>> = {
  '-': '⁻',
  0: '⁰',
  1: '¹',
  2: '²',
  3: '³',
  4: '⁴',
  5: '⁵',
  6: '⁶',
  7: '⁷',
  8: '⁸',
  9: '⁹',
};
const superscript = (power: number) => [...String(power)].map((c) => SUPERSCRIPTS[c] ?? c).join('');

export function plotText(lang?: Language): PlotText {
  const key = (name: string) => t(`cost.plot.${name}`, undefined, lang);
  const text = costText(lang);
  return {
    title: key('title'),
    xLabel: key('xLabel'),
    yLabel: key('yLabel'),
    shader: key('shader'),
    texture: key('texture'),
    same: key('same'),
    front: key('front'),
    zero: key('zero'),
    reference: key('reference'),
    // Decimals down to a thousandth of a degree, then powers of ten.
    errorTick: (degrees) => {
      const power = Math.round(Math.log10(degrees));
      return power >= -3 ? text.degrees(degrees, Math.max(0, -power)) : `10${superscript(power)}°`;
    },
    timeTick: (ratio) => num(ratio, 2, lang),
  };
}

/** How the times were taken, line by line: the setup, the fixed costs, the noise floor, the loop. */
export function harnessLines(run: TimingRun, renderer: string, lang?: Language): string[] {
  const text = costText(lang);
  const probe = (id: string) => run.probes.find((p) => p.id === id);
  const constant = probe('constant');
  const reference = probe('reference');
  const lines = [
    t(
      'cost.harness.setup',
      { method: t(`cost.method.${run.method}`, undefined, lang), renderer, draws: run.draws, size: run.size, repeats: run.repeats },
      lang,
    ),
    ...(run.draws !== run.drawsAsked ? [t('cost.harness.raised', { asked: run.drawsAsked, draws: run.draws }, lang)] : []),
    t('cost.harness.fixed', { share: text.percent(run.fixedShare) }, lang),
  ];
  if (constant)
    lines.push(t('cost.harness.constant', { ns: num(constant.grossNsPerFragment, 1, lang), share: text.percent(run.constantShare) }, lang));
  const again = probe('reference-again');
  if (again) {
    lines.push(t('cost.harness.again', { ratio: text.interval(again.ratio) }, lang));
    if (again.ratio && !(again.ratio.low <= 1 && again.ratio.high >= 1)) lines.push(t('cost.harness.noisy', undefined, lang));
  }
  for (const loop of run.probes.filter(
    (p): p is ProbeResult & { iterations: number } => p.kind === 'synthetic' && p.iterations !== undefined,
  )) {
    const extra = loop.nsPerFragment && reference?.nsPerFragment ? loop.nsPerFragment.value - reference.nsPerFragment.value : NaN;
    lines.push(t('cost.harness.loop', { n: loop.iterations, ratio: text.interval(loop.ratio), ns: num(extra, 1, lang) }, lang));
  }
  const textures = Object.values(run.textures);
  if (textures.length > 1) lines.push(t('cost.harness.textures', { side: textures[0].width, levels: textures[0].levels }, lang));
  const decoded = Object.entries(run.textures)
    .filter(([, texture]) => texture?.path === 'cpu-decoded')
    .map(([format]) => format);
  if (decoded.length) lines.push(t('cost.harness.decoded', { formats: decoded.join(', ') }, lang));
  return lines;
}
