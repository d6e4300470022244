/**
 * The lesson page: loads the assets, builds the renderer, and wires the controls, the orbit
 * and the URL to one Scene. Every change makes a new scene and asks for one frame.
 */
import { LessonAssets } from './load-assets';
import { Renderer, type RendererStatus } from './scene/renderer';
import { defaultScene, DEFAULT_VIEW, EFFECT_NAMES, normalMapFor, type Effects, type EffectName, type Scene, type View } from './scene/scene';
import { byId, showMessages } from './ui/dom';
import { statusMessages, type Message } from './ui/messages';
import { attachOrbit } from './ui/orbit';
import { formatViewQuery, parseViewQuery } from './ui/url-state';

declare global {
  interface Window {
    /** For tests and curious students in the devtools console. */
    normalMapLab?: {
      renderer: Renderer;
      scene(): Scene;
      setScene(scene: Scene): void;
      firstFrameAt: number | null;
    };
  }
}

const canvas = byId('view', HTMLCanvasElement);
const statusList = byId('status', HTMLUListElement);
const azimuth = byId('light-azimuth', HTMLInputElement);
const elevation = byId('light-elevation', HTMLInputElement);
const azimuthValue = byId('light-azimuth-value', HTMLOutputElement);
const elevationValue = byId('light-elevation-value', HTMLOutputElement);
const effectBoxes = new Map<EffectName, HTMLInputElement>(EFFECT_NAMES.map((name) => [name, byId(`fx-${name}`, HTMLInputElement)]));

const parsed = parseViewQuery(location.search);
let scene: Scene = { ...defaultScene(), view: parsed.view, effects: parsed.effects };
let notes: Message[] = parsed.problems.map((text) => ({ kind: 'warning', text }));
let rendererStatus: RendererStatus | null = null;

function render(): void {
  showMessages(statusList, [...(rendererStatus ? statusMessages(rendererStatus) : []), ...notes]);
}

function syncControls(): void {
  for (const [name, box] of effectBoxes) box.checked = scene.effects[name];
  effectBoxes.get('zFromXY')!.disabled = !scene.effects.normalMap;
  azimuth.value = String(Math.round(scene.view.lightAzimuth));
  elevation.value = String(Math.round(scene.view.lightElevation));
  azimuthValue.textContent = azimuth.value;
  elevationValue.textContent = elevation.value;
}

let urlTimer = 0;
function syncUrl(): void {
  clearTimeout(urlTimer);
  urlTimer = window.setTimeout(() => {
    history.replaceState(null, '', `${location.pathname}${formatViewQuery(scene)}${location.hash}`);
  }, 200);
}

async function start(): Promise<void> {
  showMessages(statusList, [{ kind: 'info', text: 'Loading the textures…' }]);
  const assets = await LessonAssets.load();
  // The first frame waits for the map the first scene reads; later maps load when asked for.
  const firstMap = normalMapFor(scene.effects);
  if (firstMap) await assets.ensureNormalMap(firstMap);
  const renderer = new Renderer({
    canvas,
    assets,
    scene,
    onStatus: (status) => {
      rendererStatus = status;
      render();
    },
    onFrame: () => {
      if (lab.firstFrameAt === null) {
        lab.firstFrameAt = performance.now();
        performance.mark('first-lit-frame');
      }
    },
  });
  assets.onNormalMapSettled = (name, error) => {
    if (error) {
      const text = `The ${name} normal map could not be used: ${error.message} The last image stays.`;
      if (!notes.some((note) => note.text === text)) notes = [...notes, { kind: 'error', text }];
      render();
    } else {
      renderer.requestFrame();
    }
  };
  const setScene = (next: Scene) => {
    scene = next;
    renderer.setScene(scene);
    syncControls();
    syncUrl();
  };
  const setView = (view: View) => setScene({ ...scene, view });
  const setEffects = (effects: Effects) => setScene({ ...scene, effects });
  const lab = { renderer, scene: () => scene, setScene, firstFrameAt: null as number | null };
  window.normalMapLab = lab;

  for (const [name, box] of effectBoxes) {
    box.addEventListener('change', () => setEffects({ ...scene.effects, [name]: box.checked }));
  }
  azimuth.addEventListener('input', () => setView({ ...scene.view, lightAzimuth: Number(azimuth.value) }));
  elevation.addEventListener('input', () => setView({ ...scene.view, lightElevation: Number(elevation.value) }));
  byId('reset-view', HTMLButtonElement).addEventListener('click', () => setView({ ...DEFAULT_VIEW }));
  attachOrbit({ element: canvas, getView: () => scene.view, onChange: setView });
  new ResizeObserver(() => renderer.requestFrame()).observe(canvas);
  syncControls();
}

syncControls();
start().catch((error: unknown) => {
  notes = [...notes, { kind: 'error', text: error instanceof Error ? error.message : String(error) }];
  render();
});
