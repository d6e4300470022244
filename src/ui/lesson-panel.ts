/**
 * The lesson panel: the guided steps, the language switch, "show me the mistake", and the
 * fragment-shader editor with its status line and its buttons (compile, reset, share,
 * download). Every edit is saved before it is compiled; compiling waits for a pause in typing
 * (about 150 ms) unless Ctrl/Cmd + Enter asks for it now.
 */
import { encodeShare, ShareError } from '../editor/share';
import { loadStepText, saveStepText } from '../editor/storage';
import type { ShaderEditor, ShaderEditorOptions } from '../editor/editor';
import { LANGUAGES, STEPS, type Language, type Step } from '../lesson/steps';
import type { RendererStatus } from '../scene/renderer';
import { summarise } from '../shader/info-log';
import { byId, showMessages } from './dom';
import type { Message } from './messages';

export const COMPILE_DELAY_MS = 150;

const UI: Record<Language, Record<string, string>> = {
  es: {
    steps: 'Pasos de la lección', language: 'Idioma', compile: 'Compilar (Ctrl+Intro)', reset: 'Restaurar el paso',
    share: 'Compartir', download: 'Descargar .glsl', editor: 'Shader de fragmentos, editable. Tab sangra la línea; Escape y luego Tab sale del editor', compiling: 'compilando…',
    compiled: 'compilado en', linkCopied: 'Enlace copiado: lleva este shader en la URL.', linkReady: 'El enlace lleva este shader en la URL (en la barra de direcciones).',
  },
  en: {
    steps: 'Lesson steps', language: 'Language', compile: 'Compile (Ctrl+Enter)', reset: 'Reset step',
    share: 'Share', download: 'Download .glsl', editor: 'Fragment shader, editable. Tab indents; Escape then Tab leaves the editor', compiling: 'compiling…',
    compiled: 'compiled in', linkCopied: 'Link copied: it carries this shader in the URL.', linkReady: 'The link in the address bar now carries this shader.',
  },
};

export interface LessonPanelOptions {
  step: Step;
  language: Language;
  /** Text to start the step with instead of its saved or original shader (a share link). */
  sharedText: string | null;
  onStep(step: Step): void;
  onLanguage(language: Language): void;
  /** The text to draw with: called after the pause in typing, or at once for Ctrl+Enter. */
  onCompile(step: Step, text: string): void;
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
  private compiling = false;
  /** The pause in typing before a compile; tests may lengthen it to prove Ctrl+Enter. */
  compileDelayMs = COMPILE_DELAY_MS;

  constructor(private readonly options: LessonPanelOptions) {
    this.step = options.step;
    this.language = options.language;
    this.text = options.sharedText ?? loadStepText(this.step.id) ?? this.step.shader;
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
    if (this.status) this.showStatus(this.status);
  }

  /** After each frame's status: diagnostics on their lines, the status line, the warnings. */
  showStatus(status: RendererStatus): void {
    this.status = status;
    this.compiling = false;
    const ui = UI[this.language];
    const diagnostics = status.error?.diagnostics ?? status.warnings;
    this.editor?.showDiagnostics(diagnostics);
    const line = byId('compile-status', HTMLSpanElement);
    if (status.error) {
      line.textContent = summarise(status.error.diagnostics.length ? status.error.diagnostics : [{ severity: 'error', at: null, message: status.error.message }]);
      line.className = 'compile-status error';
    } else {
      const warnings = status.warnings.length ? `, ${summarise(status.warnings)}` : '';
      line.textContent = status.lastBuildMs === null ? '' : `${ui.compiled} ${status.lastBuildMs.toFixed(0)} ms${warnings}`;
      line.className = 'compile-status';
    }
    this.renderNotes();
  }

  private edited(text: string): void {
    this.text = text;
    // Saved first: whatever happens next, the student's text is kept.
    const saved = saveStepText(this.step.id, text);
    this.saveProblem = saved.ok ? null : saved.reason;
    this.renderNotes();
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => this.compileNow(), this.compileDelayMs);
  }

  compileNow(): void {
    clearTimeout(this.timer);
    this.compiling = true;
    byId('compile-status', HTMLSpanElement).textContent = UI[this.language].compiling;
    this.options.onCompile(this.step, this.text);
  }

  isCompiling(): boolean {
    return this.compiling;
  }

  setStep(step: Step, sharedText: string | null = null): void {
    clearTimeout(this.timer);
    this.step = step;
    this.text = sharedText ?? loadStepText(step.id) ?? step.shader;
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
    if (this.editor) this.editor.replace(this.step.shader, this.step.file);
    else this.edited(this.step.shader);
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
    const url = URL.createObjectURL(new Blob([this.text], { type: 'text/plain' }));
    const link = document.createElement('a');
    link.href = url;
    link.download = this.step.file.replace(/\.frag$/, '.glsl');
    link.click();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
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
    mistake.hidden = !this.step.hasMistake;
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
        messages.push({ kind: 'warning', text: `The shader does not declare "${name}", which the app sets: getUniformLocation returns null (−1 in C) and the uniform call does nothing.` });
      }
      for (const [a, b, unit] of status.samplerClashes) {
        messages.push({ kind: 'warning', text: `Samplers "${a}" and "${b}" both read texture unit ${unit}: one of them reads the other's texture.` });
      }
    }
    showMessages(byId('editor-messages', HTMLUListElement), messages);
  }
}
