/**
 * The lesson page's entry: everything is assembled in src/app/ (docs/architecture.md shows the
 * rooms); this file only starts it.
 */
import { startLesson } from './app/lesson-app';

startLesson();
