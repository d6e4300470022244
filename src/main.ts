/**
 * The lesson page: loads the assets, builds the renderer, and wires the controls, the orbit,
 * the split view, the workbench and the URL to one Scene. Every change makes a new scene and
 * asks for one frame.
 */
import { ASSETS } from './assets/manifest';
import { fetchAsset, loadColourTexture } from './load-assets';
import { ContextUnavailableError } from './gl/context';
import { Renderer, type CompileAnswer, type RendererStatus, type TextureSource } from './scene/renderer';
import { defaultScene, DEFAULT_VIEW, EFFECT_NAMES, planPasses, type EffectName, type MapChoice, type Scene, type View } from './scene/scene';
import { NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type EncodeQuality, type NormalFormat } from './texture/normal-formats';
import { byId, showMessages } from './ui/dom';
import { statusMessages, type Message } from './ui/messages';
import { attachOrbit } from './ui/orbit';
import { attachDivider } from './ui/split-view';
import { formatViewQuery, parseViewQuery } from './ui/url-state';
import { decodeShare, ShareError } from './editor/share';
import { DEFAULT_STEP, languageFrom, LANGUAGES, stepById, type Language } from './lesson/steps';
import { LessonPanel } from './ui/lesson-panel';
import { attachCostPanel } from './ui/cost-panel';
import { drawErrorPicture, gainSentence, renderLegend, renderNumbers, renderTilt, sideLabel } from './ui/workbench-panel';
import { EncoderCancelled, EncoderClient } from './workbench/encoder-client';
import { MapSet } from './workbench/map-set';
import { MeshLibrary } from './scene/mesh-library';
import { MESH_NAMES, type MeshName } from './scene/meshes';
import type { SourceFile } from './workbench/protocol';

declare global {
  interface Window {
    /** For tests and curious students in the devtools console. */
    normalMapLab?: {
      renderer: Renderer;
      scene(): Scene;
      setScene(scene: Scene): void;
      maps(): MapSet;
      firstFrameAt: number | null;
      editorReady: boolean;
      lesson: LessonPanel;
      /** The cost-of-accuracy measurement (loaded on first use). */
      measure(options?: import('./measure/run').MeasureOptions): Promise<import('./measure/run').CostResult[]>;
      /** The same scene in three.js: pixel difference and frame-time ratio (loaded on first use). */
      compareWithThree(): Promise<import('./measure/three-compare').ThreeComparison>;
    };
  }
}

const canvas = byId('view', HTMLCanvasElement);
const statusList = byId('status', HTMLUListElement);
const azimuth = byId('light-azimuth', HTMLInputElement);
const elevation = byId('light-elevation', HTMLInputElement);
const azimuthValue = byId('light-azimuth-value', HTMLOutputElement);
const elevationValue = byId('light-elevation-value', HTMLOutputElement);
const leftSelect = byId('map-left', HTMLSelectElement);
const rightSelect = byId('map-right', HTMLSelectElement);
const labelLeft = byId('label-left', HTMLParagraphElement);
const labelRight = byId('label-right', HTMLParagraphElement);
const fileInput = byId('map-file', HTMLInputElement);
const qualitySelect = byId('quality', HTMLSelectElement);
const work = byId('work', HTMLDivElement);
const progress = byId('progress', HTMLProgressElement);
const workLabel = byId('work-label', HTMLSpanElement);
const workMessages = byId('work-messages', HTMLUListElement);
const effectBoxes = new Map<EffectName, HTMLInputElement>(EFFECT_NAMES.map((name) => [name, byId(`fx-${name}`, HTMLInputElement)]));
const meshSelect = byId('mesh', HTMLSelectElement);
const overlayAt = byId('overlay-at', HTMLSelectElement);
const overlayLength = byId('overlay-length', HTMLInputElement);
const overlayOnTop = byId('overlay-on-top', HTMLInputElement);
const MESH_LABELS: Record<MeshName, string> = { cube: 'The lesson’s cube', 'scaled-cube': 'The cube, scaled non-uniformly', sphere: 'Sphere', 'torus-knot': 'Torus knot', 'hard-cases': 'Hard cases' };
meshSelect.replaceChildren(...MESH_NAMES.map((name) => new Option(MESH_LABELS[name], name)));

for (const select of [leftSelect, rightSelect]) {
  const options = NORMAL_FORMAT_NAMES.map((format) => new Option(NORMAL_FORMATS[format].label, format));
  if (select === rightSelect) options.push(new Option('none (no split)', 'none'));
  select.replaceChildren(...options);
}
renderLegend(byId('legend-bar', HTMLDivElement), byId('legend-ticks', HTMLDivElement));

const parsed = parseViewQuery(location.search);
let notes: Message[] = parsed.problems.map((text) => ({ kind: 'warning', text }));
const startStep = stepById(parsed.step ?? DEFAULT_STEP) ?? stepById(DEFAULT_STEP)!;
if (parsed.step !== null && !stepById(parsed.step)) notes.push({ kind: 'warning', text: 'Ignored step: not a step of the lesson.' });
const language: Language = LANGUAGES.includes(parsed.language as Language) ? (parsed.language as Language) : languageFrom(navigator.languages ?? [navigator.language]);
/** However the picture fares, the editor starts loading this long after the page's script at the latest. */
const EDITOR_AT_THE_LATEST_MS = 400;
let scene: Scene = {
  ...defaultScene(),
  mesh: parsed.mesh,
  view: parsed.view,
  // A step brings its own effects and maps unless the link names them.
  effects: parsed.given.effects ? parsed.effects : { ...parsed.effects, ...startStep.effects, mistake: false },
  maps: parsed.given.maps ? parsed.maps : { ...startStep.maps },
};
let workNotes: Message[] = [];
let rendererStatus: RendererStatus | null = null;

function addNote(list: 'page' | 'work', message: Message): void {
  const target = list === 'page' ? notes : workNotes;
  if (target.some((note) => note.text === message.text)) return;
  if (list === 'page') notes = [...notes, message];
  else workNotes = [...workNotes, message];
}

let sharedText: string | null = null;
let shareProblem: string | null = null;
try {
  sharedText = decodeShare(location.hash);
} catch (error) {
  shareProblem = error instanceof ShareError ? error.message : 'The shared shader in this link could not be read.';
}

// Set once the renderer exists; the lesson panel calls them on a step change and after an edit.
let setSceneFromLesson: ((scene: Scene) => void) | null = null;
let compileFromLesson: ((file: string, text: string, own: string) => CompileAnswer | null) | null = null;
/** No WebGL2 at all: nothing will ever compile here. */
let noWebGL2 = false;
const lesson = new LessonPanel({
  step: startStep,
  language,
  sharedText,
  onStep: (step) => setSceneFromLesson?.({ ...scene, effects: { ...scene.effects, ...step.effects, mistake: false }, maps: { ...step.maps }, variant: undefined }),
  onLanguage: () => syncUrl(),
  onCompile: (step, text) => (noWebGL2 ? 'no-webgl2' : compileFromLesson?.(step.file, text, step.shader) ?? 'context-lost'),
});

/**
 * The editor never waits on the picture: it loads after the first frame (so the cube comes
 * first), or as soon as the page knows no frame is coming (no WebGL2, a lost context, a shader
 * that does not build), or after a short while whatever happened — an event that may never
 * come is never the only way in.
 */
let editorRequested = false;
function loadEditor(): void {
  if (editorRequested) return;
  editorRequested = true;
  void import('./editor/editor').then(({ createShaderEditor }) => {
    lesson.attachEditor(createShaderEditor);
    if (window.normalMapLab) window.normalMapLab.editorReady = true;
    editorReady = true;
  }).catch((error: unknown) => lesson.addNote({ kind: 'error', text: `The editor could not load: ${error instanceof Error ? error.message : String(error)}` }));
}
let editorReady = false;
setTimeout(loadEditor, EDITOR_AT_THE_LATEST_MS);
if (shareProblem) lesson.addNote({ kind: 'warning', text: `${shareProblem} The step’s own shader is shown.` });

let urlTimer = 0;
function syncUrl(): void {
  clearTimeout(urlTimer);
  urlTimer = window.setTimeout(() => {
    const step = lesson.currentStep().id;
    const extra: Record<string, string> = step === DEFAULT_STEP ? {} : { step };
    if (scene.mesh !== 'cube') extra.mesh = scene.mesh;
    extra.lang = byId('language', HTMLSelectElement).value;
    history.replaceState(null, '', `${location.pathname}${formatViewQuery(scene, extra)}${location.hash}`);
  }, 200);
}

async function start(): Promise<void> {
  showMessages(statusList, [{ kind: 'info', text: 'Loading the textures…' }]);
  const client = new EncoderClient(() => new Worker(new URL('./workbench/encode-worker.ts', import.meta.url), { type: 'module' }));
  const [colour, bc1, bc1xy] = await Promise.all([loadColourTexture(), fetchAsset(ASSETS.normalBC1), fetchAsset(ASSETS.normalBC1XY)]);
  const builtIn = new MapSet(client, {
    name: 'wavy',
    width: 512,
    height: 512,
    quality: qualitySelect.value as EncodeQuality,
    // The exact surface, as `npm run assets` encodes it: the measured DXT1 variants are the committed files.
    file: async () => ({ kind: 'wavy', name: 'wavy', width: 512, height: 512 }),
    given: { bc1, 'bc1-xy': bc1xy },
  });
  let maps = builtIn;
  /** A map someone brought: being read (`opening`), then encoded (`incoming`) until adopted. */
  let opening: string | null = null;
  let incoming: MapSet | null = null;

  const meshes = new MeshLibrary((name, error) => {
    if (error) addNote('page', { kind: 'error', text: `The ${name} mesh could not be built: ${error.message}` });
    else renderer.requestFrame();
    render();
  });
  const source = (set: MapSet): TextureSource => ({
    colour,
    normalMap: (format) => set.normalMap(format),
    errorImage: (format) => set.errorImage(format),
    items: (mesh) => meshes.items(mesh),
  });

  const render = () => {
    const formats = planPasses(scene).map((pass) => pass.format);
    showMessages(statusList, [...(rendererStatus ? statusMessages(rendererStatus, formats) : []), ...notes]);
    showMessages(workMessages, workNotes);
  };

  const renderWorkbench = () => {
    const passes = planPasses(scene);
    const split = passes.length > 1;
    labelLeft.textContent = scene.effects.normalMap ? sideLabel(maps, scene.maps.left) : '';
    labelRight.textContent = split && scene.maps.right ? sideLabel(maps, scene.maps.right) : '';
    renderNumbers(byId('numbers', HTMLTableElement), maps);
    byId('gain', HTMLParagraphElement).textContent = gainSentence(maps);
    renderTilt(byId('tilt', HTMLTableElement), maps);
    drawErrorPicture(byId('error-left', HTMLCanvasElement), byId('error-left-caption', HTMLElement), maps, scene.maps.left);
    drawErrorPicture(byId('error-right', HTMLCanvasElement), byId('error-right-caption', HTMLElement), maps, scene.maps.right);
    const busy = incoming ?? maps;
    work.hidden = !busy.progress && !opening;
    if (work.hidden) {
      workLabel.textContent = ''; // the work ended: what became of it is in the messages below
      progress.value = 0;
    } else if (opening && !incoming) {
      progress.removeAttribute('value'); // indeterminate while the Worker decodes the file
      workLabel.textContent = `Reading ${opening}…`;
    } else if (busy.progress) {
      progress.value = busy.progress.fraction;
      const { format, quality, fraction } = busy.progress;
      workLabel.textContent = `${incoming ? `Encoding ${incoming.name}` : 'Encoding'}: ${NORMAL_FORMATS[format].label}, ${quality} effort, ${Math.round(fraction * 100)} %`;
    }
  };

  const renderer = new Renderer({
    canvas,
    source: source(maps),
    scene,
    onStatus: (status) => {
      rendererStatus = status;
      render();
      lesson.showStatus(status);
      // No frame is coming for now: the student needs the editor to see why and to fix it.
      if (status.contextLost || (status.error && !status.fallback)) loadEditor();
    },
    onFrame: () => {
      if (lab.firstFrameAt === null) {
        lab.firstFrameAt = performance.now();
        performance.mark('first-lit-frame');
        // The editor is not needed for the first picture: load it once the cube is on screen.
        loadEditor();
        // Offline after this visit: the service worker precaches the whole site (a no-op in `npm run dev`).
        // A new version waits until every tab of the lesson is closed, so nothing reloads under a student.
        void import('virtual:pwa-register').then(({ registerSW }) => registerSW({
          immediate: true,
          onNeedRefresh: () => addNote('page', { kind: 'info', text: 'A newer version of the lesson is ready: it is used the next time the lesson is opened.' }),
          // Offline use is an extra (private windows and some browsers refuse service workers): say so quietly.
          onRegisterError: (error: unknown) => console.info(`The lesson will not work offline: ${error instanceof Error ? error.message : String(error)}`),
        }));
      }
    },
  });
  compileFromLesson = (file, text, own) => renderer.setFragment({ name: file, source: text }, { name: file, source: own });
  lesson.compileNow();

  const divider = attachDivider({
    divider: byId('divider', HTMLDivElement),
    track: canvas,
    onChange: (fraction) => setMaps({ ...scene.maps, divider: fraction }),
  });

  const syncControls = () => {
    for (const [name, box] of effectBoxes) box.checked = scene.effects[name];
    effectBoxes.get('errorView')!.disabled = !scene.effects.normalMap;
    leftSelect.value = scene.maps.left;
    rightSelect.value = scene.maps.right ?? 'none';
    meshSelect.value = scene.mesh;
    overlayAt.value = scene.overlay.at;
    overlayLength.value = String(scene.overlay.length);
    overlayOnTop.checked = scene.overlay.onTop;
    azimuth.value = String(Math.round(scene.view.lightAzimuth));
    elevation.value = String(Math.round(scene.view.lightElevation));
    azimuthValue.textContent = azimuth.value;
    elevationValue.textContent = elevation.value;
    const passes = planPasses(scene);
    divider.show(passes.length > 1 ? passes[0].to : null);
  };

  /** What is on screen is asked for: the variants the passes draw, at the current effort. */
  const requestShown = (set: MapSet) => {
    for (const pass of planPasses(scene)) if (pass.format) set.request(pass.format);
  };
  const setScene = (next: Scene) => {
    scene = next;
    requestShown(incoming ?? maps);
    renderer.setScene(scene);
    syncControls();
    renderWorkbench();
    syncUrl();
  };
  const setView = (view: View) => setScene({ ...scene, view });
  const setMaps = (choice: MapChoice) => setScene({ ...scene, maps: choice });

  const watch = (set: MapSet) => {
    set.onChange = () => {
      // A frame only when this set has something new to draw: idle stays idle.
      if (set === maps && (renderer.isWaiting || set.progress === null)) renderer.requestFrame();
      for (const format of NORMAL_FORMAT_NAMES) {
        const failure = set.failure(format);
        if (failure) addNote('work', { kind: 'error', text: `${NORMAL_FORMATS[format].label} of ${set.name}: ${failure}` });
      }
      if (set === incoming) adoptIfReady(set);
      renderWorkbench();
      render();
    };
  };
  watch(builtIn);

  /** A map someone brought replaces the current one once both sides' formats are made. */
  const adoptIfReady = (set: MapSet) => {
    const wanted = planPasses(scene).map((pass) => pass.format).filter((f): f is NormalFormat => f !== null);
    if (wanted.some((format) => set.failure(format))) {
      incoming = null;
      addNote('work', { kind: 'error', text: `${set.name} could not be encoded; the previous maps stay.` });
      return;
    }
    if (wanted.every((format) => set.variant(format))) {
      incoming = null;
      maps = set;
      renderer.setSource(source(set));
      requestShown(set);
      addNote('work', { kind: 'info', text: `Now showing ${set.name} (${set.width}×${set.height}).` });
    }
  };

  const bringMap = async (file: File) => {
    workNotes = [];
    incoming?.cancel();
    incoming = null;
    opening = file.name;
    renderWorkbench();
    render();
    const isDDS = /\.dds$/i.test(file.name);
    const quality = qualitySelect.value as EncodeQuality;
    try {
      const sourceFile: SourceFile = { kind: isDDS ? 'dds' : 'image', name: file.name, bytes: await file.arrayBuffer() };
      const set = await MapSet.open(client, { name: file.name, file: sourceFile, quality });
      if (opening !== file.name) return; // cancelled, or another file came since
      incoming = set;
      watch(set);
      requestShown(set);
    } catch (error) {
      if (!(error instanceof EncoderCancelled)) {
        addNote('work', { kind: 'error', text: `${file.name} could not be used: ${error instanceof Error ? error.message : String(error)} The previous maps stay.` });
      }
    } finally {
      if (opening === file.name) opening = null;
      renderWorkbench();
      render();
    }
  };

  setSceneFromLesson = setScene;
  attachCostPanel((options) => lab.measure(options), (result) => {
    if (!result) return setScene({ ...scene, variant: undefined });
    if (result.kind === 'texture' && maps.quality !== result.quality) {
      qualitySelect.value = result.quality;
      maps.setQuality(result.quality);
    }
    setScene({ ...scene, mesh: result.mesh, effects: { ...scene.effects, ...result.effects }, maps: { left: result.format, right: null, divider: 0.5 }, variant: result.defines });
  });
  const lab = {
    renderer, scene: () => scene, setScene, maps: () => maps, firstFrameAt: null as number | null, editorReady, lesson,
    measure: async (options?: import('./measure/run').MeasureOptions) => (await import('./measure/run')).measureCosts(lab, options),
    compareWithThree: async () => (await import('./measure/run')).measureAgainstThree(lab),
  };
  window.normalMapLab = lab;

  for (const [name, box] of effectBoxes) {
    box.addEventListener('change', () => setScene({ ...scene, effects: { ...scene.effects, [name]: box.checked } }));
  }
  meshSelect.addEventListener('change', () => {
    const mesh = meshSelect.value as MeshName;
    // The hard cases stand in a row: look at them from the front, from further away.
    const view = mesh === 'hard-cases' ? { ...scene.view, yaw: 0, pitch: 0, distance: 11 } : scene.view;
    setScene({ ...scene, mesh, view, effects: { ...scene.effects, normalMatrix: mesh === 'hard-cases' || scene.effects.normalMatrix } });
  });
  overlayAt.addEventListener('change', () => setScene({ ...scene, overlay: { ...scene.overlay, at: overlayAt.value as 'vertices' | 'faces' } }));
  overlayLength.addEventListener('input', () => setScene({ ...scene, overlay: { ...scene.overlay, length: Number(overlayLength.value) } }));
  overlayOnTop.addEventListener('change', () => setScene({ ...scene, overlay: { ...scene.overlay, onTop: overlayOnTop.checked } }));
  leftSelect.addEventListener('change', () => setMaps({ ...scene.maps, left: leftSelect.value as NormalFormat }));
  rightSelect.addEventListener('change', () => setMaps({ ...scene.maps, right: rightSelect.value === 'none' ? null : (rightSelect.value as NormalFormat) }));
  azimuth.addEventListener('input', () => setView({ ...scene.view, lightAzimuth: Number(azimuth.value) }));
  elevation.addEventListener('input', () => setView({ ...scene.view, lightElevation: Number(elevation.value) }));
  byId('reset-view', HTMLButtonElement).addEventListener('click', () => setView({ ...DEFAULT_VIEW }));
  byId('measure-all', HTMLButtonElement).addEventListener('click', () => NORMAL_FORMAT_NAMES.forEach((format) => maps.request(format)));
  qualitySelect.addEventListener('change', () => {
    maps.setQuality(qualitySelect.value as EncodeQuality);
    requestShown(maps);
    renderer.requestFrame();
  });
  byId('cancel', HTMLButtonElement).addEventListener('click', () => {
    const name = incoming?.name ?? opening;
    // Cancel stops whatever the bar shows: a map being brought and the current maps' measurements.
    incoming?.cancel();
    maps.cancel();
    client.cancel(); // also a file still being read
    if (name) addNote('work', { kind: 'info', text: `Cancelled ${name}; the previous maps stay.` });
    else addNote('work', { kind: 'info', text: `Cancelled the measurement of ${maps.name}; ask again with “Measure every format”.` });
    incoming = null;
    opening = null;
    renderWorkbench();
    render();
  });
  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    if (file) void bringMap(file);
    fileInput.value = '';
  });
  const viewport = byId('viewport', HTMLDivElement);
  viewport.addEventListener('dragover', (event) => event.preventDefault());
  viewport.addEventListener('drop', (event) => {
    event.preventDefault();
    const file = event.dataTransfer?.files[0];
    if (file) void bringMap(file);
  });
  attachOrbit({ element: canvas, getView: () => scene.view, onChange: setView });
  new ResizeObserver(() => renderer.requestFrame()).observe(canvas);
  syncControls();
  renderWorkbench();
  // The numbers of what is on screen; the other formats wait for "Measure every format".
  requestShown(builtIn);
}

start().catch((error: unknown) => {
  const text = error instanceof ContextUnavailableError
    ? `${error.message} So nothing is drawn here; the lesson's text and the editor still work. Try a current browser, or turn on its hardware acceleration.`
    : error instanceof Error ? error.message : String(error);
  if (error instanceof ContextUnavailableError) {
    noWebGL2 = true;
    // The debugging handle still answers what there is (the lesson, no frame); the rest says why it is missing.
    const present = { firstFrameAt: null, editorReady, lesson };
    window.normalMapLab ??= new Proxy(present, {
      get(target, key) {
        if (key in target) return target[key as keyof typeof present];
        throw new ContextUnavailableError(`normalMapLab.${String(key)}: there is no renderer without WebGL2.`);
      },
    }) as unknown as NonNullable<Window['normalMapLab']>;
  }
  notes = [...notes, { kind: 'error', text }];
  showMessages(statusList, notes);
  lesson.compileNow();
  loadEditor();
});
