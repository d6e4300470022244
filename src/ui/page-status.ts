/**
 * "What the GPU got": the renderer's status in sentences, then the page's own notes, each once,
 * in the page's language (said again when it changes).
 */
import { onLanguage } from '../i18n/i18n';
import { say, type Phrase } from '../i18n/phrase';
import type { RendererStatus } from '../scene/renderer';
import type { NormalFormat } from '../texture/normal-formats/registry';
import { byId, showMessages } from './dom';
import { said, statusMessages, type Message, type Note } from './messages';

export class PageStatus {
  private notes: Note[] = [];
  private renderer: RendererStatus | null = null;
  /** What the page is doing before the renderer reports (loading the textures), or null. */
  private working: Phrase | null = null;
  private readonly list = byId('status', HTMLUListElement);
  /** What a side shows, where its format's name would not say it (set once the maps are there). */
  private sideName: (format: NormalFormat) => Phrase | undefined = () => undefined;

  constructor(private readonly formats: () => ReadonlyArray<NormalFormat | null>) {
    onLanguage(() => this.render());
  }

  /** Names the sides by what they show (the workbench's variants' own labels), from now on. */
  nameSides(name: (format: NormalFormat) => Phrase | undefined): void {
    this.sideName = name;
    this.render();
  }

  get rendererStatus(): RendererStatus | null {
    return this.renderer;
  }

  add(note: Note): void {
    if (!this.notes.some((known) => say(known.phrase) === say(note.phrase))) this.notes = [...this.notes, note];
    this.render();
  }

  setRenderer(status: RendererStatus): void {
    this.renderer = status;
    this.render();
  }

  /** A working state, shown until it is set to null (its end is said by what replaces it). */
  setWorking(phrase: Phrase | null): void {
    this.working = phrase;
    this.render();
  }

  render(): void {
    const working: Message[] = this.working ? [{ kind: 'info', text: say(this.working) }] : [];
    const formats = this.formats();
    const names = formats.map((format) => {
      const phrase = format ? this.sideName(format) : undefined;
      return phrase && say(phrase);
    });
    const status = this.renderer ? statusMessages(this.renderer, formats, names) : [];
    showMessages(this.list, [...working, ...status, ...this.notes.map(said)]);
  }
}
