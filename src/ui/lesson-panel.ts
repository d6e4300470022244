/**
 * The lesson panel: the guided steps, the language switch, "show me the mistake", and the
 * fragment-shader editor with its status line and its buttons (compile, reset, share,
 * download). Every edit is saved before it is compiled; compiling waits for a pause in typing
 * (about 150 ms) unless Ctrl/Cmd + Enter asks for it now.
 */
import type { SaveResult } from '../editor/storage';
import type { ShaderEditor, ShaderEditorOptions } from '../editor/editor';
import { language, LANGUAGES, onLanguage, setLanguage, t, type Language } from '../i18n/i18n';
import { say, type Phrase } from '../i18n/phrase';
import { STEPS, type Step } from '../lesson/steps';
import type { CompileAnswer, RendererStatus } from '../scene/renderer';
import type { Diagnostic } from '../shader/info-log';
import { loadLanguage } from '../i18n/table';
import { byId, showMessages } from './dom';
import { downloadFile } from './download';
import { missingUniformMessage, said, type Message, type Note } from './messages';

export const COMPILE_DELAY_MS = 150;

/** The note that the student's own text stays as it is when the language changes. */
const KEPT_NOTE: Note = { kind: 'info', phrase: { key: 'lesson.keptText' } };

/** "2 errors, 1 warning": the status line's count of what the compiler said. */
function summarise(diagnostics: readonly Diagnostic[]): string {
  const errors = diagnostics.filter((d) => d.severity === 'error').length;
  const warnings = diagnostics.length - errors;
  const count = (n: number, what: string) => t(`lesson.${what}.${n === 1 ? 'one' : 'other'}`, { count: n });
  return [errors && count(errors, 'errors'), warnings && count(warnings, 'warnings')].filter(Boolean).join(', ') || t('lesson.noMessages');
}

/**
 * Where a step's text comes from and goes to. The default: the step's own shader, and the
 * student's edit of it saved under the step's id. The exercise mode (src/ui/exercise-panel.ts)
 * gives the starter and the student's answer instead.
 */
export interface StepTexts {
  /** The text the step starts from, its comments in `lang`. */
  original(step: Step, lang: Language): string;
  /** The same text with a marker for each comment (src/shader/shader-comments.ts): its code, before the page's texts are in. */
  template(step: Step): string;
  load(step: Step): string | null;
  save(step: Step, text: string): SaveResult;
  /** Forgets the saved text: the step shows its own again, in the page's language. */
  clear(step: Step): void;
  /** Whether "show me the mistake" means anything for the text (it switches the step's own shader's SHOW_MISTAKE blocks). */
  showsMistake(step: Step): boolean;
}

export interface LessonPanelOptions {
  step: Step;
  /** Text to start the step with instead of its saved or original shader (a share link). */
  sharedText: string | null;
  onStep(step: Step): void;
  /**
   * The text to draw with: called after the pause in typing, or at once for Ctrl+Enter. Answers
   * for that very text, or says why there is no answer yet ('context-lost': it comes with the
   * renderer's status once the context is back) or ever ('no-webgl2').
   */
  onCompile(step: Step, text: string): CompileAnswer | 'context-lost' | 'no-webgl2';
  /** Where the texts come from and are saved to (src/app/exercise-book.ts, `exerciseTexts`). */
  texts: StepTexts;
}

export class LessonPanel {
  private step: Step;
  private text: string;
  private editor: ShaderEditor | null = null;
  private timer = 0;
  private notes: Note[] = [];
  private saveProblem: Phrase | null = null;
  private status: RendererStatus | null = null;
  /** The last compile's result, shown in the status line and on the editor's lines. */
  private answer: CompileAnswer | 'context-lost' | 'no-webgl2' | null = null;
  /** The pause in typing before a compile; tests may lengthen it to prove Ctrl+Enter. */
  compileDelayMs = COMPILE_DELAY_MS;
  private readonly texts: StepTexts;
  /** The language the text was last shown in: a text that is that language's original follows the next one. */
  private shownIn: Language;

  constructor(private readonly options: LessonPanelOptions) {
    this.step = options.step;
    this.texts = options.texts;
    this.shownIn = language();
    this.text = options.sharedText ?? this.texts.load(this.step) ?? this.texts.original(this.step, this.shownIn);
    this.buildStepList();
    // The Language select sets the page's one language (src/i18n); every panel follows it.
    const select = byId('language', HTMLSelectElement);
    select.value = language();
    select.addEventListener('change', () => {
      if (!(LANGUAGES as readonly string[]).includes(select.value)) return;
      const next = select.value as Language;
      // The first load carries one language's texts: the other's come first, then the page switches.
      void loadLanguage(next).then(() => setLanguage(next));
    });
    onLanguage(() => {
      select.value = language();
      this.followLanguage();
      this.renderTexts();
      this.renderAnswer();
      this.renderNotes();
    });
    byId('compile-now', HTMLButtonElement).addEventListener('click', () => this.compileNow());
    byId('reset-step', HTMLButtonElement).addEventListener('click', () => this.resetStep());
    byId('share', HTMLButtonElement).addEventListener('click', () => void this.share());
    byId('download-glsl', HTMLButtonElement).addEventListener('click', () => this.download());
    this.renderTexts();
  }

  /** The text the scene should draw with now (before the editor exists too). */
  currentText(): string {
    return this.text;
  }

  currentStep(): Step {
    return this.step;
  }

  currentLanguage(): Language {
    return language();
  }

  attachEditor(create: (options: ShaderEditorOptions) => ShaderEditor): void {
    const parent = byId('editor', HTMLDivElement);
    parent.replaceChildren();
    this.editor = create({
      parent,
      text: this.text,
      file: this.step.file,
      label: t('lesson.editor'),
      onChange: (text) => this.edited(text),
      onCompileNow: () => this.compileNow(),
    });
    this.renderAnswer();
  }

  /** The renderer's status (after a frame, a loss, a restore): what the programs drawing now say. */
  showStatus(status: RendererStatus): void {
    this.status = status;
    if (!status.contextLost && (status.lastBuildMs !== null || status.error)) {
      this.answer = { error: status.error, warnings: status.warnings, buildMs: status.lastBuildMs ?? 0, fallback: status.fallback };
    } else if (status.contextLost) {
      this.answer = 'context-lost';
    }
    this.renderAnswer();
    this.renderNotes();
  }

  /** Diagnostics on their lines and the status line, for the last answer. */
  private renderAnswer(): void {
    const line = byId('compile-status', HTMLSpanElement);
    const answer = this.answer;
    line.className = 'compile-status';
    if (answer === null) {
      line.textContent = '';
    } else if (answer === 'context-lost' || answer === 'no-webgl2') {
      line.textContent = t(answer === 'context-lost' ? 'lesson.waiting' : 'lesson.noWebGL');
      line.className = 'compile-status warning';
    } else if (answer.error) {
      this.editor?.showDiagnostics(
        answer.error.diagnostics.length ? answer.error.diagnostics : [{ severity: 'error', at: null, message: answer.error.message }],
      );
      line.textContent = summarise(
        answer.error.diagnostics.length ? answer.error.diagnostics : [{ severity: 'error', at: null, message: answer.error.message }],
      );
      line.className = 'compile-status error';
    } else {
      this.editor?.showDiagnostics(answer.warnings);
      const warnings = answer.warnings.length ? `, ${summarise(answer.warnings)}` : '';
      line.textContent = `${t('lesson.compiled', { ms: (answer.buildMs ?? 0).toFixed(0) })}${warnings}`;
    }
  }

  private edited(text: string): void {
    this.text = text;
    // Saved first: whatever happens next, the student's text is kept. The step's own text is no
    // edit: nothing is kept, so it follows the language.
    let saved: SaveResult = { ok: true };
    if (text === this.texts.original(this.step, language())) this.texts.clear(this.step);
    else saved = this.texts.save(this.step, text);
    this.saveProblem = saved.ok ? null : saved.reason;
    this.renderNotes();
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => this.compileNow(), this.compileDelayMs);
  }

  /** Compiles the text now; the answer is for this very text (or says why it has to wait). */
  compileNow(): void {
    clearTimeout(this.timer);
    this.answer = this.options.onCompile(this.step, this.text);
    this.renderAnswer();
    this.renderNotes();
  }

  setStep(step: Step, sharedText: string | null = null): void {
    clearTimeout(this.timer);
    this.step = step;
    this.text = sharedText ?? this.texts.load(step) ?? this.texts.original(step, language());
    this.shownIn = language();
    this.notes = [];
    this.editor?.replace(this.text, step.file);
    this.renderTexts();
    this.options.onStep(step);
    this.compileNow();
  }

  addNote(note: Note): void {
    if (!this.notes.some((known) => say(known.phrase) === say(note.phrase))) this.notes = [...this.notes, note];
    this.renderNotes();
  }

  private resetStep(): void {
    this.notes = this.notes.filter((note) => note.phrase.key !== KEPT_NOTE.phrase.key);
    this.replaceText(this.texts.original(this.step, language()));
  }

  /** One undoable edit (Ctrl+Z brings the text before it back), saved or forgotten as any edit. */
  private replaceText(text: string): void {
    if (this.editor) this.editor.replace(text, this.step.file);
    else this.edited(text);
  }

  /**
   * After a change of language: the step's own text, untouched, comes in the new language; a text
   * the student wrote (or was shared) is never touched, and the page says it keeps it.
   */
  private followLanguage(): void {
    const before = this.shownIn;
    const now = language();
    this.shownIn = now;
    if (before === now) return;
    if (this.text === this.texts.original(this.step, before)) this.replaceText(this.texts.original(this.step, now));
    else if (this.text !== this.texts.original(this.step, now)) this.addNote(KEPT_NOTE);
  }

  private async share(): Promise<void> {
    const text = this.text;
    // fflate's deflate comes with the first share, not with the page.
    const { encodeShare, ShareError } = await import('../editor/share');
    let hash: string;
    try {
      hash = encodeShare(text);
    } catch (error) {
      if (error instanceof ShareError) this.addNote({ kind: 'warning', phrase: error.phrase });
      return;
    }
    history.replaceState(null, '', `${location.pathname}${location.search}#${hash}`);
    try {
      await navigator.clipboard.writeText(location.href);
      this.addNote({ kind: 'info', phrase: { key: 'lesson.linkCopied' } });
    } catch {
      this.addNote({ kind: 'info', phrase: { key: 'lesson.linkReady' } });
    }
  }

  private download(): void {
    downloadFile(this.step.file.replace(/\.frag$/, '.glsl'), this.text, 'text/plain');
  }

  private buildStepList(): void {
    const list = byId('steps', HTMLOListElement);
    list.replaceChildren(
      ...STEPS.map((step) => {
        const item = document.createElement('li');
        const button = document.createElement('button');
        button.type = 'button';
        button.dataset.step = step.id;
        button.addEventListener('click', () => this.setStep(step));
        item.append(button);
        return item;
      }),
    );
  }

  private renderTexts(): void {
    // The buttons and labels of the panel are markup (data-i18n); the step's texts are the step's own.
    const text = this.step.text[language()];
    byId('step-title', HTMLHeadingElement).textContent = text.title;
    byId('step-body', HTMLParagraphElement).textContent = text.body;
    const mistake = byId('mistake-row', HTMLLabelElement);
    mistake.hidden = !this.step.hasMistake || !this.texts.showsMistake(this.step);
    byId('mistake-label', HTMLSpanElement).textContent = text.mistake ?? '';
    for (const button of byId('steps', HTMLOListElement).querySelectorAll('button')) {
      const step = STEPS.find((s) => s.id === button.dataset.step)!;
      button.textContent = step.text[language()].title;
      button.setAttribute('aria-current', step.id === this.step.id ? 'step' : 'false');
    }
    this.editor?.setLabel(t('lesson.editor'));
  }

  private renderNotes(): void {
    const messages: Message[] = this.notes.map(said);
    if (this.saveProblem) messages.push({ kind: 'warning', text: say(this.saveProblem) });
    const status = this.status;
    if (status) {
      for (const name of status.missingUniforms) {
        messages.push(missingUniformMessage(name));
      }
      for (const [a, b, unit] of status.samplerClashes) {
        messages.push({ kind: 'warning', text: t('lesson.samplerClash', { a, b, unit }) });
      }
    }
    showMessages(byId('editor-messages', HTMLUListElement), messages);
  }
}
