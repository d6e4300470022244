/**
 * The lesson panel: the guided steps, the language switch, "show me the mistake", and the
 * fragment-shader editor with its status line and its buttons (compile, reset, share,
 * download). Every edit is saved before it is compiled; compiling waits for a pause in typing
 * (about 150 ms) unless Ctrl/Cmd + Enter asks for it now.
 */
import { encodeShare, ShareError } from '../editor/share';
import { loadStepText, saveStepText, type SaveResult } from '../editor/storage';
import type { ShaderEditor, ShaderEditorOptions } from '../editor/editor';
import { LANGUAGES, STEPS, type Language, type Step } from '../lesson/steps';
import type { CompileAnswer, RendererStatus } from '../scene/renderer';
import { summarise } from '../shader/info-log';
import { byId, showMessages } from './dom';
import { downloadFile } from './download';
import { missingUniformMessage, type Message } from './messages';

export const COMPILE_DELAY_MS = 150;

const UI: Record<Language, Record<string, string>> = {
  es: {
    steps: 'Pasos de la lección', language: 'Idioma', compile: 'Compilar (Ctrl+Intro)', reset: 'Restaurar el paso',
    share: 'Compartir', download: 'Descargar .glsl', editor: 'Shader de fragmentos, editable. Tab sangra la línea; Escape y luego Tab sale del editor',
    waiting: 'esperando a la GPU: se compila cuando vuelva el contexto', noWebGL: 'sin WebGL2: no se puede compilar aquí',
    compiled: 'compilado en', linkCopied: 'Enlace copiado: lleva este shader en la URL.', linkReady: 'El enlace lleva este shader en la URL (en la barra de direcciones).',
  },
  en: {
    steps: 'Lesson steps', language: 'Language', compile: 'Compile (Ctrl+Enter)', reset: 'Reset step',
    share: 'Share', download: 'Download .glsl', editor: 'Fragment shader, editable. Tab indents; Escape then Tab leaves the editor',
    waiting: 'waiting for the GPU: it compiles when the context is back', noWebGL: 'no WebGL2: nothing can be compiled here',
    compiled: 'compiled in', linkCopied: 'Link copied: it carries this shader in the URL.', linkReady: 'The link in the address bar now carries this shader.',
  },
};

/**
 * Where a step's text comes from and goes to. The default: the step's own shader, and the
 * student's edit of it saved under the step's id. The exercise mode (src/ui/exercise-panel.ts)
 * gives the starter and the student's answer instead.
 */
export interface StepTexts {
  original(step: Step): string;
  load(step: Step): string | null;
  save(step: Step, text: string): SaveResult;
  /** Whether "show me the mistake" means anything for the text (it switches the step's own shader's SHOW_MISTAKE blocks). */
  showsMistake(step: Step): boolean;
}

const OWN_TEXTS: StepTexts = {
  original: (step) => step.shader,
  load: (step) => loadStepText(step.id),
  save: (step, text) => saveStepText(step.id, text),
  showsMistake: () => true,
};

export interface LessonPanelOptions {
  step: Step;
  language: Language;
  /** Text to start the step with instead of its saved or original shader (a share link). */
  sharedText: string | null;
  onStep(step: Step): void;
  onLanguage(language: Language): void;
  /**
   * The text to draw with: called after the pause in typing, or at once for Ctrl+Enter. Answers
   * for that very text, or says why there is no answer yet ('context-lost': it comes with the
   * renderer's status once the context is back) or ever ('no-webgl2').
   */
  onCompile(step: Step, text: string): CompileAnswer | 'context-lost' | 'no-webgl2';
  /** Where the texts come from (default: each step's own shader and its saved edit). */
  texts?: StepTexts;
}

export class LessonPanel {
  private step: Step;
  private language: Language;
  private text: string;
  private editor: ShaderEditor | null = null;
  private timer = 0;
  private notes: Message[] = [];
  private saveProblem: string | null = null;
  private status: RendererStatus | null = null;
  /** The last compile's result, shown in the status line and on the editor's lines. */
  private answer: CompileAnswer | 'context-lost' | 'no-webgl2' | null = null;
  /** The pause in typing before a compile; tests may lengthen it to prove Ctrl+Enter. */
  compileDelayMs = COMPILE_DELAY_MS;
  private readonly texts: StepTexts;

  constructor(private readonly options: LessonPanelOptions) {
    this.step = options.step;
    this.language = options.language;
    this.texts = options.texts ?? OWN_TEXTS;
    this.text = options.sharedText ?? this.texts.load(this.step) ?? this.texts.original(this.step);
    this.buildStepList();
    const language = byId('language', HTMLSelectElement);
    language.replaceChildren(...LANGUAGES.map((l) => new Option(l === 'es' ? 'Español' : 'English', l)));
    language.value = this.language;
    language.addEventListener('change', () => this.setLanguage(language.value as Language));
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
    return this.language;
  }

  attachEditor(create: (options: ShaderEditorOptions) => ShaderEditor): void {
    const parent = byId('editor', HTMLDivElement);
    parent.replaceChildren();
    this.editor = create({
      parent,
      text: this.text,
      file: this.step.file,
      label: UI[this.language].editor,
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
    const ui = UI[this.language];
    const line = byId('compile-status', HTMLSpanElement);
    const answer = this.answer;
    line.className = 'compile-status';
    if (answer === null) {
      line.textContent = '';
    } else if (answer === 'context-lost' || answer === 'no-webgl2') {
      line.textContent = answer === 'context-lost' ? ui.waiting : ui.noWebGL;
      line.className = 'compile-status warning';
    } else if (answer.error) {
      this.editor?.showDiagnostics(answer.error.diagnostics.length ? answer.error.diagnostics : [{ severity: 'error', at: null, message: answer.error.message }]);
      line.textContent = summarise(answer.error.diagnostics.length ? answer.error.diagnostics : [{ severity: 'error', at: null, message: answer.error.message }]);
      line.className = 'compile-status error';
    } else {
      this.editor?.showDiagnostics(answer.warnings);
      const warnings = answer.warnings.length ? `, ${summarise(answer.warnings)}` : '';
      line.textContent = `${ui.compiled} ${(answer.buildMs ?? 0).toFixed(0)} ms${warnings}`;
    }
  }

  private edited(text: string): void {
    this.text = text;
    // Saved first: whatever happens next, the student's text is kept.
    const saved = this.texts.save(this.step, text);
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
    this.text = sharedText ?? this.texts.load(step) ?? this.texts.original(step);
    this.notes = [];
    this.editor?.replace(this.text, step.file);
    this.renderTexts();
    this.options.onStep(step);
    this.compileNow();
  }

  setLanguage(language: Language): void {
    this.language = language;
    byId('language', HTMLSelectElement).value = language;
    this.renderTexts();
    this.options.onLanguage(language);
  }

  addNote(message: Message): void {
    if (!this.notes.some((note) => note.text === message.text)) this.notes = [...this.notes, message];
    this.renderNotes();
  }

  private resetStep(): void {
    // One undoable edit: Ctrl+Z brings the student's text back.
    if (this.editor) this.editor.replace(this.texts.original(this.step), this.step.file);
    else this.edited(this.texts.original(this.step));
  }

  private async share(): Promise<void> {
    const ui = UI[this.language];
    let hash: string;
    try {
      hash = encodeShare(this.text);
    } catch (error) {
      if (error instanceof ShareError) this.addNote({ kind: 'warning', text: error.message });
      return;
    }
    history.replaceState(null, '', `${location.pathname}${location.search}#${hash}`);
    try {
      await navigator.clipboard.writeText(location.href);
      this.addNote({ kind: 'info', text: ui.linkCopied });
    } catch {
      this.addNote({ kind: 'info', text: ui.linkReady });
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
    const ui = UI[this.language];
    const text = this.step.text[this.language];
    document.documentElement.lang = this.language;
    byId('steps-nav', HTMLElement).setAttribute('aria-label', ui.steps);
    byId('language-label', HTMLLabelElement).textContent = ui.language;
    byId('compile-now', HTMLButtonElement).textContent = ui.compile;
    byId('reset-step', HTMLButtonElement).textContent = ui.reset;
    byId('share', HTMLButtonElement).textContent = ui.share;
    byId('download-glsl', HTMLButtonElement).textContent = ui.download;
    byId('step-title', HTMLHeadingElement).textContent = text.title;
    byId('step-body', HTMLParagraphElement).textContent = text.body;
    const mistake = byId('mistake-row', HTMLLabelElement);
    mistake.hidden = !this.step.hasMistake || !this.texts.showsMistake(this.step);
    byId('mistake-label', HTMLSpanElement).textContent = text.mistake ?? '';
    for (const button of byId('steps', HTMLOListElement).querySelectorAll('button')) {
      const step = STEPS.find((s) => s.id === button.dataset.step)!;
      button.textContent = step.text[this.language].title;
      button.setAttribute('aria-current', step.id === this.step.id ? 'step' : 'false');
    }
    this.editor?.view.contentDOM.setAttribute('aria-label', ui.editor);
  }

  private renderNotes(): void {
    const messages: Message[] = [...this.notes];
    if (this.saveProblem) messages.push({ kind: 'warning', text: this.saveProblem });
    const status = this.status;
    if (status) {
      for (const name of status.missingUniforms) {
        messages.push(missingUniformMessage(name));
      }
      for (const [a, b, unit] of status.samplerClashes) {
        messages.push({ kind: 'warning', text: `Samplers "${a}" and "${b}" both read texture unit ${unit}: one of them reads the other's texture.` });
      }
    }
    showMessages(byId('editor-messages', HTMLUListElement), messages);
  }
}
