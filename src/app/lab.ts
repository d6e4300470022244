/**
 * `window.normalMapLab`: the page's handle for tests and for curious students in the devtools
 * console, defined here once.
 */
import type { MeasureLab, CostResult, MeasureOptions } from '../measure/run';
import type { AliasingFigures, AliasingSetup, HighlightCase } from '../measure/highlight-aliasing';
import type { ThreeComparison } from '../measure/three-compare';
import type { ModelNormalComparison } from '../measure/three-model';
import type { ExercisePanel } from '../ui/exercise-panel';
import type { LessonPanel } from '../ui/lesson-panel';
import type { Loupe } from '../ui/loupe';

export interface Lab extends MeasureLab {
  /** performance.now() of the first lit frame, or null before it. */
  firstFrameAt: number | null;
  editorReady: boolean;
  lesson: LessonPanel;
  /** The exercise mode: its check, its last answer, the progress. */
  exercise?: ExercisePanel;
  /** Brings files as a drop on the cube does (a model with its files, or a map), once the page is built. */
  bring?(files: readonly File[]): Promise<void>;
  /** The loupe, once the renderer exists. */
  loupe?: Loupe;
  /** Toksvig's kept-length textures made so far: in their Worker, and on the page's thread (where no Worker could). */
  keptLengths?: Readonly<{ worker: number; page: number }>;
  /** The cost-of-accuracy measurement (loaded on first use). */
  measure(options?: MeasureOptions): Promise<CostResult[]>;
  /**
   * A distant highlight against its supersampled truth, for each case of effects: mean error and
   * flicker over the setup's poses (src/measure/highlight-aliasing.ts, loaded on first use).
   */
  measureHighlight(
    setup: AliasingSetup,
    cases: readonly HighlightCase[],
  ): Promise<{ figures: Record<string, AliasingFigures>; truthMs: number }>;
  /** The same scene in three.js: pixel difference and frame-time ratio (loaded on first use). */
  compareWithThree(): Promise<ThreeComparison>;
  /**
   * The model on screen drawn by three.js from the same .glb bytes: its shading normals against
   * the lab's, per pixel (loaded on first use; the scene must be showing that model).
   */
  compareModelWithThree(glb: ArrayBuffer): Promise<ModelNormalComparison>;
}

declare global {
  interface Window {
    normalMapLab?: Lab;
  }
}
