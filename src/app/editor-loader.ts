/**
 * The editor never waits on the picture: it loads after the first frame (so the cube comes
 * first), or as soon as the page knows no frame is coming (no WebGL2, a lost context, a shader
 * that does not build), or a short while after the page's script runs whatever happened. An
 * event that may never come is never the only way in.
 */
import { phraseOf } from '../i18n/phrase';
import type { LessonPanel } from '../ui/lesson-panel';

/**
 * However the picture fares, the editor starts loading this long after the page's script at the
 * latest. Every known way of getting no frame (no WebGL2, a lost context, nothing that builds)
 * loads it at once; this is the net under the unknown ones, late enough that on a slow machine
 * CodeMirror's start (tens of milliseconds of main thread) does not land before the first frame.
 */
export const EDITOR_AT_THE_LATEST_MS = 1000;

export class EditorLoader {
  private requested = false;
  ready = false;
  private readonly listeners: Array<() => void> = [];

  constructor(private readonly lesson: LessonPanel) {
    setTimeout(() => this.load(), EDITOR_AT_THE_LATEST_MS);
  }

  /** Calls `listener` once the editor is in the page. */
  onReady(listener: () => void): void {
    if (this.ready) listener();
    else this.listeners.push(listener);
  }

  /** Starts loading the editor (once; later calls do nothing). */
  load(): void {
    if (this.requested) return;
    this.requested = true;
    import('../editor/editor')
      .then(({ createShaderEditor }) => {
        this.lesson.attachEditor(createShaderEditor);
        this.ready = true;
        for (const listener of this.listeners.splice(0)) listener();
      })
      .catch((error: unknown) => {
        this.lesson.addNote({ kind: 'error', phrase: { key: 'lesson.editorFailed', vars: { reason: phraseOf(error) } } });
      });
  }
}
