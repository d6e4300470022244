/**
 * The printable progress report: for every step with an exercise, its state, when it passed and
 * how many checks it took, from the progress saved in this browser; printed alone (the page's
 * other parts are hidden while `printing-report` is on the body). Texts through the table of
 * texts (src/i18n/strings/exercise.ts), into the page as text only.
 */
import { language, t } from '../i18n/i18n';
import { STEPS } from '../lesson/steps';
import type { Progress } from '../exercise/progress';
import type { ExerciseBook } from './exercise-panel';

/** Fills `dialog` with the report of `progress` and opens it. */
export function showProgressReport(dialog: HTMLDialogElement, progress: Progress, book: Pick<ExerciseBook, 'stepIds' | 'stateOf'>): void {
  const lang = language();
  const date = (at: number) => new Date(at).toLocaleString(lang === 'es' ? 'es-ES' : 'en-GB', { dateStyle: 'medium', timeStyle: 'short' });
  const title = document.createElement('h2');
  title.textContent = t('exercise.report.title');
  const table = document.createElement('table');
  table.className = 'numbers';
  const head = table.createTHead().insertRow();
  for (const key of ['step', 'state', 'passedAt', 'checks']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = t(`exercise.report.${key}`);
    head.append(th);
  }
  const body = table.createTBody();
  let passed = 0;
  for (const step of STEPS) {
    if (!book.stepIds.includes(step.id)) continue;
    const record = progress[step.id];
    const state = book.stateOf(progress, step.id);
    if (state === 'passed') passed++;
    const row = body.insertRow();
    row.dataset.step = step.id;
    for (const text of [
      step.text[lang].title,
      t(`exercise.report.state.${state}`),
      record?.passedAt ? date(record.passedAt) : '—',
      String(record?.checks ?? 0),
    ])
      row.insertCell().textContent = text;
  }
  const summary = document.createElement('p');
  summary.textContent = t('exercise.report.summary', { passed, total: book.stepIds.length });
  const note = document.createElement('p');
  note.className = 'hint';
  note.textContent = t('exercise.report.note', { date: date(Date.now()) });
  const buttons = document.createElement('div');
  buttons.className = 'report-buttons';
  const print = document.createElement('button');
  print.type = 'button';
  print.textContent = t('exercise.report.print');
  print.addEventListener('click', () => {
    document.body.classList.add('printing-report');
    window.addEventListener('afterprint', () => document.body.classList.remove('printing-report'), { once: true });
    window.print();
  });
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = t('exercise.report.close');
  close.addEventListener('click', () => dialog.close());
  buttons.append(print, close);
  dialog.setAttribute('aria-label', t('exercise.report.title'));
  dialog.replaceChildren(title, summary, table, note, buttons);
  if (!dialog.open) dialog.showModal();
}
