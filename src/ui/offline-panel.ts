/**
 * The offline control, at the top of the page: "Make the whole lesson available offline" with the
 * size still to download, then a progress bar and Cancel while it downloads, and how it ended.
 * Only DOM: src/app/offline.ts does the work and says what to show. Hidden until the page has a
 * service worker to keep the files (none in private windows, some browsers, or `npm run dev`).
 */
import { num, onLanguage, t } from '../i18n/i18n';
import { say, type Phrase } from '../i18n/phrase';
import { byId } from './dom';

/** What the control shows. Sizes in bytes. */
export type OfflineState =
  | { kind: 'offer'; missing: number }
  | { kind: 'working'; done: number; total: number }
  | { kind: 'stopped'; missing: number }
  | { kind: 'failed'; missing: number; reason: Phrase }
  | { kind: 'done'; total: number };

/** Megabytes (10⁶ bytes, as data plans count them), one decimal, as the page's language writes numbers. */
function size(bytes: number): string {
  return t('unit.mb', { value: num(bytes / 1e6, 1) });
}

export class OfflinePanel {
  private readonly root = byId('offline', HTMLElement);
  private readonly start = document.createElement('button');
  private readonly progress = document.createElement('progress');
  private readonly cancel = document.createElement('button');
  private readonly line = document.createElement('span');
  private state: OfflineState | null = null;

  constructor(actions: { onStart(): void; onCancel(): void }) {
    this.start.type = 'button';
    this.start.id = 'offline-all';
    this.cancel.type = 'button';
    this.cancel.id = 'offline-cancel';
    this.progress.id = 'offline-progress';
    this.progress.max = 1;
    this.line.id = 'offline-status';
    this.line.setAttribute('role', 'status');
    this.line.setAttribute('aria-live', 'polite');
    this.start.addEventListener('click', () => actions.onStart());
    this.cancel.addEventListener('click', () => actions.onCancel());
    this.root.replaceChildren(this.start, this.progress, this.cancel, this.line);
    onLanguage(() => this.render());
  }

  show(state: OfflineState): void {
    this.state = state;
    this.render();
  }

  private render(): void {
    const state = this.state;
    this.root.hidden = state === null;
    if (!state) return;
    const missing = state.kind === 'offer' || state.kind === 'stopped' || state.kind === 'failed' ? state.missing : 0;
    this.start.hidden = state.kind === 'working' || state.kind === 'done' || missing === 0;
    this.start.textContent = t('offline.all', { size: size(missing) });
    this.progress.hidden = this.cancel.hidden = state.kind !== 'working';
    this.progress.setAttribute('aria-label', t('offline.progress'));
    this.cancel.textContent = t('offline.cancel');
    if (state.kind === 'working') {
      this.progress.value = state.total > 0 ? Math.min(1, state.done / state.total) : 0;
      this.line.textContent = t('offline.working', { done: size(state.done), total: size(state.total) });
    } else if (state.kind === 'done') {
      this.line.textContent = t('offline.done', { size: size(state.total) });
    } else if (state.kind === 'stopped') {
      this.line.textContent = t('offline.stopped', { size: size(missing) });
    } else if (state.kind === 'failed') {
      this.line.textContent = t('offline.failed', { size: size(missing), reason: say(state.reason) });
    } else {
      this.line.textContent = '';
    }
  }
}
