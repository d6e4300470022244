/**
 * The label over one half of the canvas: which map that half draws, with its figures. A wide
 * canvas shows the whole line; a narrow one (a phone, chosen in CSS by the canvas's own width)
 * shows a button with the format and the mean, and the rest one tap away, below it. All three
 * are in the label; CSS shows one form and hides the other from everyone, screen readers too.
 * Text only, through textContent.
 */
import { t } from '../i18n/i18n';
import type { SideLabelText } from './workbench-panel';

export class SideLabel {
  private readonly full = document.createElement('span');
  private readonly toggle = document.createElement('button');
  private readonly rest = document.createElement('span');

  constructor(
    private readonly element: HTMLElement,
    private readonly side: 'left' | 'right',
  ) {
    this.full.className = 'side-full';
    this.toggle.type = 'button';
    this.toggle.className = 'side-short';
    this.rest.className = 'side-rest';
    this.rest.id = `${element.id}-rest`;
    this.toggle.setAttribute('aria-controls', this.rest.id);
    this.toggle.addEventListener('click', () => this.setOpen(this.rest.hidden));
    this.setOpen(false);
    element.replaceChildren(this.full, this.toggle, this.rest);
    element.hidden = true;
  }

  /** Shows the label of a map drawn on this side, or hides it (null: nothing of a map to say). */
  show(text: SideLabelText | null): void {
    this.element.hidden = text === null;
    if (!text) return;
    this.full.textContent = text.full;
    // Two lines, the format over its mean: narrower than one line, so the cube shows between the labels.
    this.toggle.replaceChildren(...text.short.map((line) => Object.assign(document.createElement('span'), { textContent: line })));
    // The side first, as the page says it elsewhere ("Left: DXT1 (BC1) · mean 0.72°"): the visible words stay in the name.
    this.toggle.setAttribute(
      'aria-label',
      t(this.side === 'left' ? 'page.side.left' : 'page.side.right', { what: text.short.join(' · ') }),
    );
    this.rest.textContent = text.rest;
  }

  private setOpen(open: boolean): void {
    this.rest.hidden = !open;
    this.toggle.setAttribute('aria-expanded', String(open));
  }
}
