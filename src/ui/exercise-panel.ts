/**
 * The exercise panel: the switch between the exercise (the student writes the step's shader,
 * starting from its TODOs) and the worked example (the step's own shader), the teachers' links
 * for both, "Check my shader" with its verdict, the known mistake it resembles, the heat map,
 * the progress marks in the step list and the printable progress report. Every text through
 * the table of texts (src/i18n/strings/exercise.ts), and into the page as text only.
 *
 * The check itself (src/exercise/check-runner.ts) is loaded on the first press; what it answers
 * is shown by ./check-result.ts, the report made by ./progress-report.ts.
 */
import { language, onLanguage, t } from '../i18n/i18n';
import { loadTexts } from '../i18n/table';
import type { Step } from '../lesson/steps';
import type { CheckResult, CheckRunner } from '../exercise/check-runner';
import type { loadProgress, Progress, recordCheck, stateOf } from '../exercise/progress';
import type { Exercise, ExerciseMode } from '../exercise/starters';
import type { Renderer } from '../scene/renderer';
import type { NormalFormat } from '../texture/normal-formats/registry';
import { checkResultNodes, type ShownResult } from './check-result';
import { byId } from './dom';
import type { LessonPanel } from './lesson-panel';
import { showProgressReport } from './progress-report';

/** The mode the page is in, read by the lesson panel's texts and written by this panel. */
export interface ModeHolder {
  current: ExerciseMode;
}

/** The exercises, the student's record and the check, as the page hands them over (src/app/exercise-book.ts). */
export interface ExerciseBook {
  /** The steps that have an exercise, in the lesson's order. */
  stepIds: readonly string[];
  exerciseFor(step: Step): Exercise | null;
  loadProgress(): ReturnType<typeof loadProgress>;
  recordCheck: typeof recordCheck;
  /** False when the browser would not keep it. */
  saveProgress(progress: Progress): boolean;
  stateOf: typeof stateOf;
  /** The check, loaded on the first press (it brings the float targets and the comparison). */
  checkRunner(): Promise<typeof CheckRunner>;
}

export interface ExercisePanelOptions {
  lesson: LessonPanel;
  book: ExerciseBook;
  mode: ModeHolder;
  /** After a switch of mode (the URL writes it). */
  onMode(mode: ExerciseMode): void;
}

interface Shown {
  stepId: string;
  result: ShownResult;
}

export class ExercisePanel {
  private renderer: Renderer | 'none' | null = null;
  private requestMap: (format: NormalFormat) => void = () => {};
  private runner: CheckRunner | null = null;
  private running: Promise<CheckResult | null> | null = null;
  private progress: Progress;
  private progressProblem: string | null = null;
  private shown: Shown | null = null;
  /** The check runner's pose budget, for the tests that need the "too slow" answer (null: its own). */
  poseBudgetMs: number | null = null;
  private readonly root: HTMLElement;
  private readonly modeRoot: HTMLElement;
  private readonly elements: {
    legend: HTMLLegendElement;
    radios: Record<ExerciseMode, HTMLInputElement>;
    labels: Record<ExerciseMode, HTMLSpanElement>;
    hint: HTMLParagraphElement;
    check: HTMLButtonElement;
    report: HTMLButtonElement;
    links: Record<ExerciseMode, HTMLAnchorElement>;
    status: HTMLParagraphElement;
    result: HTMLDivElement;
  };
  private readonly dialog: HTMLDialogElement;

  constructor(private readonly options: ExercisePanelOptions) {
    this.root = byId('exercise', HTMLDivElement);
    this.modeRoot = byId('exercise-mode', HTMLDivElement);
    const read = this.options.book.loadProgress();
    this.progress = read.progress;
    if (read.problem) this.progressProblem = t('exercise.problem.progress');
    this.elements = this.build();
    this.dialog = document.createElement('dialog');
    this.dialog.className = 'progress-report';
    this.dialog.id = 'progress-report';
    document.body.append(this.dialog);
    onLanguage(() => this.render());
    this.render();
  }

  /** The renderer to check with, once it exists ('none' without WebGL2), and how to ask for a map. */
  attach(renderer: Renderer | 'none', requestMap: (format: NormalFormat) => void = () => {}): void {
    this.renderer = renderer;
    this.requestMap = requestMap;
  }

  get mode(): ExerciseMode {
    return this.options.mode.current;
  }

  /** The last answer shown, for the tests and the devtools. */
  get lastResult(): CheckResult | null {
    const result = this.shown?.result;
    return result && result.kind !== 'error' && result.kind !== 'no-webgl2' ? result : null;
  }

  currentProgress(): Progress {
    return this.progress;
  }

  /** A new step is shown: its answer, links and switch. */
  showStep(step: Step): void {
    if (this.shown && this.shown.stepId !== step.id) this.shown = null;
    this.render();
  }

  setMode(mode: ExerciseMode): void {
    if (mode === this.options.mode.current) return;
    this.options.mode.current = mode;
    this.shown = null;
    // The same step again, with the mode's text (saved per step and mode).
    this.options.lesson.setStep(this.options.lesson.currentStep());
    this.options.onMode(mode);
    this.render();
  }

  /** Checks the editor's text; resolves with the answer shown (null when there is nothing to check). */
  check(): Promise<CheckResult | null> {
    return this.checkText(this.options.lesson.currentText());
  }

  /** Checks `text` as the current step's answer, as if it were in the editor (the benchmark uses it). */
  checkText(text: string): Promise<CheckResult | null> {
    // The outcome's texts (verdicts, problems, mistakes) come with the first check.
    this.running ??= loadTexts('exerciseResults')
      .then(() => this.runCheck(text))
      .finally(() => {
        this.running = null;
        this.render();
      });
    return this.running;
  }

  private async runCheck(text: string): Promise<CheckResult | null> {
    const step = this.options.lesson.currentStep();
    const exercise = this.options.book.exerciseFor(step);
    if (!exercise || this.mode !== 'exercise') return null;
    if (this.renderer === 'none') {
      this.shown = { stepId: step.id, result: { kind: 'no-webgl2' } };
      return null;
    }
    this.elements.check.disabled = true;
    this.elements.status.textContent = t('exercise.checking');
    try {
      // Not before the renderer exists: the first frame comes first anyway.
      const renderer = this.renderer;
      if (!renderer) {
        this.shown = { stepId: step.id, result: { kind: 'context-lost' } };
        return this.lastResult;
      }
      const CheckRunner = await this.options.book.checkRunner();
      this.runner ??= new CheckRunner({ renderer, requestMap: (format) => this.requestMap(format) });
      if (this.poseBudgetMs !== null) this.runner.poseBudgetMs = this.poseBudgetMs;
      const result = await this.runner.check(exercise, text);
      if (result.kind === 'compared') {
        this.progress = this.options.book.recordCheck(this.progress, step.id, result.passed, Date.now());
        if (!this.options.book.saveProgress(this.progress)) this.progressProblem = t('exercise.problem.progressSave');
      }
      this.shown = { stepId: step.id, result };
      return result;
    } catch (error) {
      this.shown = { stepId: step.id, result: { kind: 'error', message: error instanceof Error ? error.message : String(error) } };
      return null;
    } finally {
      this.elements.check.disabled = false;
    }
  }

  private build(): ExercisePanel['elements'] {
    const el = <K extends keyof HTMLElementTagNameMap>(tag: K, className?: string) => {
      const element = document.createElement(tag);
      if (className) element.className = className;
      return element;
    };
    const fieldset = el('fieldset');
    const legend = el('legend');
    fieldset.append(legend);
    const radios = {} as Record<ExerciseMode, HTMLInputElement>;
    const labels = {} as Record<ExerciseMode, HTMLSpanElement>;
    for (const mode of ['exercise', 'solution'] as const) {
      const label = el('label', 'inline');
      const radio = el('input');
      radio.type = 'radio';
      radio.name = 'exercise-mode';
      radio.value = mode;
      radio.id = `exercise-mode-${mode}`;
      radio.addEventListener('change', () => {
        if (radio.checked) this.setMode(mode);
      });
      const text = el('span');
      label.append(radio, ' ', text);
      fieldset.append(label);
      radios[mode] = radio;
      labels[mode] = text;
    }
    const hint = el('p', 'exercise-hint');
    const bar = el('div', 'exercise-bar');
    const check = el('button');
    check.type = 'button';
    check.id = 'check-shader';
    check.addEventListener('click', () => void this.check());
    const report = el('button');
    report.type = 'button';
    report.id = 'progress-open';
    report.addEventListener(
      'click',
      () => void loadTexts('exerciseResults').then(() => showProgressReport(this.dialog, this.progress, this.options.book)),
    );
    const links = { exercise: el('a'), solution: el('a') };
    links.exercise.id = 'exercise-link';
    links.solution.id = 'solution-link';
    bar.append(check, report, links.exercise, links.solution);
    const status = el('p', 'exercise-status');
    status.setAttribute('role', 'status');
    status.id = 'check-status';
    const result = el('div', 'check-result');
    result.id = 'check-result';
    result.setAttribute('aria-live', 'polite'); // the verdict and the mistake are read out when they come
    this.modeRoot.replaceChildren(fieldset, hint);
    this.root.replaceChildren(bar, status, result);
    return { legend, radios, labels, hint, check, report, links, status, result };
  }

  private render(): void {
    const step = this.options.lesson.currentStep();
    const exercise = this.options.book.exerciseFor(step);
    const { elements } = this;
    this.root.hidden = exercise === null;
    this.modeRoot.hidden = exercise === null;
    this.renderBadges();
    if (!exercise) return;
    elements.legend.textContent = t('exercise.mode.legend');
    for (const mode of ['exercise', 'solution'] as const) {
      elements.labels[mode].textContent = t(`exercise.mode.${mode}`);
      elements.radios[mode].checked = this.mode === mode;
      const params = new URLSearchParams({ step: step.id, mode, lang: language() });
      elements.links[mode].href = `?${params.toString()}`;
      elements.links[mode].textContent = t(`exercise.link.${mode}`);
    }
    elements.hint.textContent = t(this.mode === 'exercise' ? 'exercise.hint.exercise' : 'exercise.hint.solution');
    elements.check.textContent = t('exercise.check');
    elements.check.hidden = this.mode !== 'exercise';
    elements.report.textContent = t('exercise.progress.open');
    if (!this.running) elements.status.textContent = this.progressProblem ?? '';
    this.renderResult();
  }

  private renderBadges(): void {
    for (const item of byId('steps', HTMLOListElement).querySelectorAll('li')) {
      const id = item.querySelector('button')?.dataset.step;
      if (!id || !this.options.book.stepIds.includes(id)) continue;
      const state = this.options.book.stateOf(this.progress, id);
      let badge = item.querySelector<HTMLSpanElement>('.step-progress');
      if (state === 'untried') {
        badge?.remove();
        continue;
      }
      if (!badge) {
        badge = document.createElement('span');
        item.append(badge);
      }
      badge.className = `step-progress ${state}`;
      badge.dataset.state = state;
      const mark = document.createElement('span');
      mark.setAttribute('aria-hidden', 'true');
      mark.textContent = state === 'passed' ? '✓' : '·';
      const words = document.createElement('span');
      words.className = 'visually-hidden';
      words.textContent = t(state === 'passed' ? 'exercise.progress.passed' : 'exercise.progress.tried');
      badge.replaceChildren(mark, words);
    }
  }

  private renderResult(): void {
    const shown = this.shown;
    const current = shown !== null && shown.stepId === this.options.lesson.currentStep().id && this.mode === 'exercise';
    this.elements.result.replaceChildren(...(current ? checkResultNodes(shown.result) : []));
  }
}
