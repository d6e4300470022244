/**
 * Translates the page's markup: an element with `data-i18n="key"` gets the key's text as its
 * text content; `data-i18n-aria-label`, `data-i18n-title`, `data-i18n-placeholder` and `data-i18n-content`
 * (the page's description) set those attributes. Text only, never markup.
 */
import { has, t } from '../i18n/i18n';

const ATTRIBUTES = [
  ['data-i18n-aria-label', 'aria-label'],
  ['data-i18n-title', 'title'],
  ['data-i18n-placeholder', 'placeholder'],
  ['data-i18n-content', 'content'],
] as const;

export function translateDom(root: ParentNode = document): void {
  for (const element of root.querySelectorAll<HTMLElement>('[data-i18n]')) {
    const key = element.dataset.i18n ?? '';
    if (has(key)) element.textContent = t(key);
  }
  for (const [data, attribute] of ATTRIBUTES) {
    for (const element of root.querySelectorAll<HTMLElement>(`[${data}]`)) {
      const key = element.getAttribute(data) ?? '';
      if (has(key)) element.setAttribute(attribute, t(key));
    }
  }
}
