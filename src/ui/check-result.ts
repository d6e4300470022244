/**
 * What "Check my shader" answers, as nodes for the exercise panel: the verdict (passed, failed,
 * or the same pictures from another interface), the details (the normals' share and worst angle,
 * NaNs, missing uniforms, the time), the known mistake it resembles and the heat map of where
 * the pictures differ; or why there was no comparison. Every text through the table of texts
 * (src/i18n/strings/exercise.ts), and into the page as text only.
 */
import { num, t } from '../i18n/i18n';
import type { CheckResult } from '../exercise/check-runner';

/** A check's answer, or why the check could not run at all. */
export type ShownResult = CheckResult | { kind: 'error'; message: string } | { kind: 'no-webgl2' };

type Compared = Extract<CheckResult, { kind: 'compared' }>;

function para(text: string, className = ''): HTMLParagraphElement {
  const p = document.createElement('p');
  p.className = className;
  p.textContent = text;
  return p;
}

/** The nodes that show `result`. */
export function checkResultNodes(result: ShownResult): HTMLElement[] {
  switch (result.kind) {
    case 'compared':
      return comparedNodes(result);
    case 'refused':
      return [para(t('exercise.problem.refused', { length: result.length, limit: result.limit }), 'check-problem')];
    case 'compile-error': {
      const first = result.error.diagnostics.find((d) => d.severity === 'error') ?? result.error.diagnostics[0];
      const message = first?.message ?? result.error.message;
      const text = first?.at
        ? t('exercise.problem.compileAt', { line: first.at.line, message })
        : t('exercise.problem.compile', { message });
      return [para(text, 'check-problem')];
    }
    case 'context-lost':
      return [para(t('exercise.problem.contextLost'), 'check-problem')];
    case 'too-slow':
      return [para(t('exercise.problem.tooSlow', { ms: Math.round(result.ms), limit: result.limitMs }), 'check-problem')];
    case 'unavailable':
      return [para(t(result.reason === 'no-float-target' ? 'exercise.problem.noFloat' : 'exercise.problem.maps'), 'check-problem')];
    case 'no-webgl2':
      return [para(t('exercise.problem.noGL'), 'check-problem')];
    case 'error':
      return [para(t('exercise.problem.failed', { message: result.message }), 'check-problem')];
  }
}

function comparedNodes(result: Compared): HTMLElement[] {
  const c = result.comparison;
  const percent = (share: number) => `${num(share * 100, share < 0.01 ? 2 : 1)} %`;
  const poses = result.plan.poses.length;
  const limit = percent(result.tolerance.share);
  const worst = percent(Math.max(c.worstShare, c.normal?.worstShare ?? 0));
  const nodes: HTMLElement[] = [];
  if (result.passed) {
    nodes.push(para(t('exercise.result.passed', { poses, worst, limit }), 'check-verdict passed'));
  } else if (result.picturesAgree) {
    nodes.push(para(t('exercise.result.failedInterface'), 'check-verdict failed'));
  } else {
    nodes.push(
      para(
        t('exercise.result.failed', { poses, share: percent(c.share), worst, limit, steps: Math.round(c.maxDifference * 255) }),
        'check-verdict failed',
      ),
    );
  }
  const details = document.createElement('ul');
  details.className = 'check-details';
  const item = (text: string) => {
    const li = document.createElement('li');
    li.textContent = text;
    details.append(li);
  };
  if (c.normal && (c.normal.differing > 0 || !result.passed))
    item(t('exercise.result.normal', { share: percent(c.normal.share), degrees: num(c.normal.maxDegrees, 1) }));
  if (c.nonFinite > 0) item(t('exercise.result.nan', { count: c.nonFinite }));
  if (result.missing.length) item(t('exercise.result.missing', { names: result.missing.join(', ') }));
  item(t('exercise.result.time', { seconds: num(result.ms / 1000, 1) }));
  nodes.push(details);
  if (!result.passed) {
    const box = document.createElement('div');
    box.className = 'check-mistake';
    if (result.mistake) {
      box.dataset.mistake = result.mistake.id;
      const name = t(`exercise.mistake.${result.mistake.id}.name`);
      box.append(
        para(t(result.mistake.exact ? 'exercise.result.mistakeExact' : 'exercise.result.mistakeClose', { name }), 'mistake-name'),
        para(t(`exercise.mistake.${result.mistake.id}.why`)),
      );
    } else {
      box.append(para(t('exercise.result.noMistake')));
    }
    nodes.push(box);
  }
  nodes.push(heatFigure(result));
  return nodes;
}

function heatFigure(result: Compared): HTMLElement {
  const figure = document.createElement('figure');
  figure.className = 'check-heat';
  const canvas = document.createElement('canvas');
  canvas.id = 'check-heat';
  canvas.width = result.heat.width;
  canvas.height = result.heat.height;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', t('exercise.heat.label'));
  canvas
    .getContext('2d')
    ?.putImageData(new ImageData(new Uint8ClampedArray(result.heat.rgba), result.heat.width, result.heat.height), 0, 0);
  const caption = document.createElement('figcaption');
  const meshes = new Set(result.plan.views.map((view) => view.mesh));
  const more = `${meshes.has('scaled-cube') ? t('exercise.heat.scaled') : ''}${meshes.has('mirrored') ? t('exercise.heat.mirrored') : ''}`;
  const maps = new Set(result.plan.views.map((view) => view.map)).size;
  const rows =
    maps > 1 ? t('exercise.heat.rowsMaps') : t(result.comparison.normal ? 'exercise.heat.rowsNormal' : 'exercise.heat.rowsColour');
  caption.textContent = t('exercise.heat.caption', { more, rows });
  figure.append(canvas, caption);
  return figure;
}
