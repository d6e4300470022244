/**
 * The Free lab's section on a distant highlight (index.html `#distance`): its paragraphs, loaded
 * with their texts the first time it opens and told again in each language (src/lesson/distance.ts),
 * and "Show me from afar", which puts the distant view on the cube and turns it.
 */
import { language, onLanguage } from '../i18n/i18n';
import { loadTexts } from '../i18n/table';
import { afarScene, distanceParagraphs } from '../lesson/distance';
import type { Scene } from '../scene/scene';
import { byId } from './dom';

export interface DistancePanelOptions {
  update(change: (scene: Scene) => Scene): void;
  /** Starts the turntable (if it is not turning already). */
  turn(): void;
}

export function attachDistancePanel(options: DistancePanelOptions): void {
  const details = byId('distance', HTMLDetailsElement);
  const text = byId('distance-text', HTMLDivElement);
  let loaded = false;
  const show = () => {
    if (!loaded) return;
    text.replaceChildren(
      ...distanceParagraphs(language()).map((paragraph) => {
        const p = document.createElement('p');
        p.className = 'hint';
        p.textContent = paragraph;
        return p;
      }),
    );
  };
  details.addEventListener('toggle', () => {
    if (!details.open || loaded) return;
    void Promise.all([loadTexts('distance'), loadTexts('cost')]).then(() => {
      loaded = true;
      show();
    });
  });
  onLanguage(show);
  byId('distance-show', HTMLButtonElement).addEventListener('click', () => {
    options.update(afarScene);
    options.turn();
  });
}
