/** Small DOM helpers. Text goes in with textContent only: nothing the user or a log wrote becomes markup. */
import type { Message } from './messages';

export function byId<T extends HTMLElement>(id: string, type: new () => T): T {
  const element = document.getElementById(id);
  if (!(element instanceof type)) throw new Error(`The page is missing #${id}.`);
  return element;
}

export function showMessages(list: HTMLElement, messages: readonly Message[]): void {
  list.replaceChildren(
    ...messages.map((message) => {
      const item = document.createElement('li');
      item.className = message.kind;
      item.textContent = message.text;
      return item;
    }),
  );
}
