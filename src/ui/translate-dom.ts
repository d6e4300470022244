/**
 * Translates the page's markup: an element with `data-i18n="key"` gets the key's text as its
 * text content; `data-i18n-aria-label`, `data-i18n-title`, `data-i18n-placeholder` and `data-i18n-content`
 * (the page's description) set those attributes. Text only, never markup.
 */
import { t } from '../i18n/i18n';

const ATTRIBUTES = [
  ['data-i18n-aria-label', 'aria-label'],
  ['data-i18n-title', 'title'],
  ['data-i18n-placeholder', 'placeholder'],
  ['data-i18n-content', 'content'],
] as const;

export function translateDom(root: ParentNode = document): void {
  for (const element of root.querySelectorAll<HTMLElement>('[data-i18n]')) {
    element.textContent = t(element.dataset.i18n ?? '');
  }
  for (const [data, attribute] of ATTRIBUTES) {
    for (const element of root.querySelectorAll<HTMLElement>(`[${data}]`)) {
      element.setAttribute(attribute, t(element.getAttribute(data) ?? ''));
    }
  }
}
