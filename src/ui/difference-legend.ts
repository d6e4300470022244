/**
 * The difference view's controls beside the cube: the choice of k and the legend that says what
 * full scale means. The picture itself is drawn by src/scene/difference-view.ts; a difference of
 * d levels (of a channel's 255) shows as min(255, k·d), so white means ⌈255 / k⌉ levels or more.
 */
import { onLanguage, t } from '../i18n/i18n';
import { DIFFERENCE_SCALES, type DifferenceScale } from '../scene/scene';
import { byId } from './dom';
import { translateDom } from './translate-dom';

/** The smallest difference, in levels of 255, that the view shows as full white at scale k. */
export function fullScaleLevels(k: number): number {
  return Math.ceil(255 / k);
}

export interface DifferenceControls {
  /** Shows the scene's state: the view on or off, whether it can be drawn, its k. */
  show(state: { on: boolean; possible: boolean; scale: DifferenceScale }): void;
}

/** Binds the k select (its choice goes to `onScale`) and keeps the legend in the page's language. */
export function attachDifferenceControls(onScale: (scale: DifferenceScale) => void): DifferenceControls {
  const select = byId('difference-scale', HTMLSelectElement);
  const legend = byId('difference-legend', HTMLDivElement);
  const text = byId('difference-legend-text', HTMLParagraphElement);
  const ticks = byId('difference-ticks', HTMLDivElement);
  const note = byId('difference-note', HTMLParagraphElement);
  let last: { on: boolean; possible: boolean; scale: DifferenceScale } = { on: false, possible: true, scale: DIFFERENCE_SCALES[1] };
  const render = () => {
    const { on, possible, scale } = last;
    select.value = String(scale);
    select.disabled = !on;
    legend.hidden = !on || !possible;
    note.hidden = !on || possible;
    note.textContent = t('views.difference.needsShading');
    const levels = fullScaleLevels(scale);
    text.textContent = t('views.difference.legend', { levels, k: scale });
    ticks.replaceChildren(
      ...[
        t('views.difference.tick.zero'),
        t('views.difference.tick.levels', { levels: levels / 2 }),
        t('views.difference.tick.full', { levels }),
      ].map((tick) => Object.assign(document.createElement('span'), { textContent: tick })),
    );
  };
  const translate = () => {
    for (const label of [byId('fx-differenceView', HTMLInputElement).closest('label'), byId('difference-scale-label', HTMLLabelElement)])
      if (label) translateDom(label);
    select.replaceChildren(...DIFFERENCE_SCALES.map((k) => new Option(t('views.difference.times', { k }), String(k))));
    render();
  };
  select.addEventListener('change', () => onScale(Number(select.value) as DifferenceScale));
  onLanguage(translate);
  translate();
  return {
    show(state) {
      last = state;
      render();
    },
  };
}
