/** "What the GPU got": the renderer's status in sentences, then the page's own notes, each once. */
import type { RendererStatus } from '../scene/renderer';
import type { NormalFormat } from '../texture/normal-formats';
import { byId, showMessages } from '../ui/dom';
import { statusMessages, type Message } from '../ui/messages';

export class PageStatus {
  private notes: Message[] = [];
  private renderer: RendererStatus | null = null;
  /** What the page is doing before the renderer reports (loading the textures), or null. */
  private working: string | null = null;
  private readonly list = byId('status', HTMLUListElement);

  constructor(private readonly formats: () => ReadonlyArray<NormalFormat | null>) {}

  get rendererStatus(): RendererStatus | null {
    return this.renderer;
  }

  add(message: Message): void {
    if (!this.notes.some((note) => note.text === message.text)) this.notes = [...this.notes, message];
    this.render();
  }

  setRenderer(status: RendererStatus): void {
    this.renderer = status;
    this.render();
  }

  /** A working state, shown until it is set to null (its end is said by what replaces it). */
  setWorking(text: string | null): void {
    this.working = text;
    this.render();
  }

  render(): void {
    const working: Message[] = this.working ? [{ kind: 'info', text: this.working }] : [];
    showMessages(this.list, [...working, ...(this.renderer ? statusMessages(this.renderer, this.formats()) : []), ...this.notes]);
  }
}
