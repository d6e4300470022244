/**
 * The lesson page, assembled: the state from the link, the lesson panel and its editor, the
 * renderer, the controls, the workbench, the cost panel, the URL and the debugging handle.
 * Every change goes through the store; the renderer draws one frame per change.
 */
import { readFigures } from '../assets/figures';
import { builtInMapById, type BuiltInMapId } from '../assets/manifest';
import { decodeShare, ShareError } from '../editor/share';
import { ContextUnavailableError } from '../gl/context';
import { fetchAsset, fetchPixels, loadColourTexture } from '../load-assets';
import { DEFAULT_STEP, languageFrom, LANGUAGES, stepById, type Language } from '../lesson/steps';
import { MeshLibrary } from '../scene/mesh-library';
import { Renderer, type TextureSource } from '../scene/renderer';
import { defaultScene, type Scene } from '../scene/scene';
import { attachCostPanel } from '../ui/cost-panel';
import { byId } from '../ui/dom';
import { LessonPanel } from '../ui/lesson-panel';
import { Loupe } from '../ui/loupe';
import { NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats';
import { parseViewQuery } from '../ui/url-state';
import { renderLegend } from '../ui/workbench-panel';
import { EncoderClient, helperCount } from '../workbench/encoder-client';
import { MapSet } from '../workbench/map-set';
import { bindControls } from './controls';
import { EditorLoader } from './editor-loader';
import type { Lab } from './lab';
import { PageStatus } from './page-status';
import { Store } from './store';
import { syncUrl } from './url-sync';
import { Workbench } from './workbench';

/** The state a link asks for, with what it asked for that could not be had. */
function fromLink(status: PageStatus): { scene: Scene; step: ReturnType<typeof stepById> & object; language: Language; sharedText: string | null; shareProblem: string | null } {
  const parsed = parseViewQuery(location.search);
  for (const text of parsed.problems) status.add({ kind: 'warning', text });
  const step = stepById(parsed.step ?? DEFAULT_STEP) ?? stepById(DEFAULT_STEP)!;
  if (parsed.step !== null && !stepById(parsed.step)) status.add({ kind: 'warning', text: 'Ignored step: not a step of the lesson.' });
  const language = LANGUAGES.includes(parsed.language as Language) ? (parsed.language as Language) : languageFrom(navigator.languages ?? [navigator.language]);
  const scene: Scene = {
    ...defaultScene(),
    mesh: parsed.mesh,
    map: parsed.map,
    shininess: parsed.shininess,
    view: parsed.view,
    // A step brings its own effects and maps unless the link names them.
    effects: parsed.given.effects ? parsed.effects : { ...parsed.effects, ...step.effects, mistake: false },
    maps: parsed.given.maps ? parsed.maps : { ...step.maps },
  };
  let sharedText: string | null = null;
  let shareProblem: string | null = null;
  try {
    sharedText = decodeShare(location.hash);
  } catch (error) {
    shareProblem = error instanceof ShareError ? error.message : 'The shared shader in this link could not be read.';
  }
  return { scene, step, language, sharedText, shareProblem };
}

export function startLesson(): void {
  const store = new Store(defaultScene());
  const status = new PageStatus(() => store.state.passes.map((pass) => pass.format));
  const link = fromLink(status);
  store.setScene(link.scene);
  // The first picture's files are asked for before anything else is built.
  const first = openFirstMap(store);
  /** The renderer once it exists; 'none' when this browser has no WebGL2. */
  let renderer: Renderer | 'none' | null = null;
  const lesson = new LessonPanel({
    step: link.step,
    language: link.language,
    sharedText: link.sharedText,
    onStep: (step) => store.update((scene) => ({ ...scene, effects: { ...scene.effects, ...step.effects, mistake: false }, maps: { ...step.maps }, variant: undefined })),
    onLanguage: () => url.now(),
    onCompile: (step, text) => {
      if (renderer === 'none') return 'no-webgl2';
      return renderer?.setFragment({ name: step.file, source: text }, { name: step.file, source: step.shader }) ?? 'context-lost';
    },
  });
  if (link.shareProblem) lesson.addNote({ kind: 'warning', text: `${link.shareProblem} The step’s own shader is shown.` });
  const url = syncUrl(store, () => ({ step: lesson.currentStep(), language: lesson.currentLanguage() }));
  const editor = new EditorLoader(lesson);
  renderLegend(byId('legend-bar', HTMLDivElement), byId('legend-ticks', HTMLDivElement));
  status.setWorking('Loading the textures…');

  startRenderer(store, status, lesson, editor, first, (made) => (renderer = made)).catch((error: unknown) => {
    status.setWorking(null);
    if (error instanceof ContextUnavailableError) {
      renderer = 'none';
      status.add({ kind: 'error', text: `${error.message} So nothing is drawn here; the lesson's text and the editor still work. Try a current browser, or turn on its hardware acceleration.` });
      // The debugging handle still answers what there is (the lesson, no frame); the rest says why it is missing.
      const present = { firstFrameAt: null, editorReady: editor.ready, lesson };
      editor.onReady(() => (present.editorReady = true));
      window.normalMapLab ??= new Proxy(present, {
        get(target, key) {
          if (key in target) return target[key as keyof typeof present];
          throw new ContextUnavailableError(`normalMapLab.${String(key)}: there is no renderer without WebGL2.`);
        },
      }) as unknown as Lab;
    } else {
      status.add({ kind: 'error', text: error instanceof Error ? error.message : String(error) });
    }
    lesson.compileNow();
    editor.load();
  });
}

/** The first map, being opened, and what settles with the first frame. */
interface FirstMap {
  client: EncoderClient;
  builtIns: BuiltInMaps;
  opening: Promise<{ set: MapSet; colour: ImageBitmap }>;
  /** Settles with the first frame (or a few seconds after the start at the latest). */
  drawn: Promise<void>;
  /** Called by the first frame. */
  firstFrame: () => void;
}

/**
 * What the first picture needs is asked for at once — the map's colour, its figures and the
 * textures on screen — before the page builds anything else; the programs build while they
 * travel (the renderer waits for them).
 */
function openFirstMap(store: Store): FirstMap {
  // The map's Worker and one helper per core (capped), which share out each encode.
  const client = new EncoderClient(() => new Worker(new URL('../workbench/encode-worker.ts', import.meta.url), { type: 'module' }), { helpers: helperCount(navigator.hardwareConcurrency) });
  let firstFrame: () => void = () => {};
  // The first frame, or a few seconds at the latest: a frame that never comes holds nothing back.
  const drawn = new Promise<void>((resolve) => {
    firstFrame = resolve;
    setTimeout(resolve, 5000);
  });
  // The error pictures wait for the first frame, unless that frame shows them (the error view).
  const errorPictures = () => (store.state.passes.some((pass) => pass.reads.errorImage) ? Promise.resolve() : drawn);
  const builtIns = new BuiltInMaps(client, () => byId('quality', HTMLSelectElement).value as 'fast' | 'high', errorPictures);
  const shownFormats = store.state.passes.map((pass) => pass.format).filter((format): format is NormalFormat => format !== null);
  const opening = builtIns.open(store.scene.map, shownFormats);
  opening.catch(() => {}); // awaited by startRenderer; this only keeps an early failure from being reported twice
  return { client, builtIns, opening, drawn, firstFrame: () => firstFrame() };
}

/** Makes the renderer (handed to `made` at once, before the first compile), waits for the first map and wires the page to it. */
async function startRenderer(store: Store, status: PageStatus, lesson: LessonPanel, editor: EditorLoader, firstMap: FirstMap, made: (renderer: Renderer) => void): Promise<void> {
  const canvas = byId('view', HTMLCanvasElement);
  const { client, builtIns, opening, drawn, firstFrame } = firstMap;
  const meshes = new MeshLibrary((name, error) => {
    if (error) status.add({ kind: 'error', text: `The ${name} mesh could not be built: ${error.message}` });
    else renderer.requestFrame();
  });
  /** Until the map is in: nothing to draw with, so no frame (and no callback before `lab` exists). */
  const nothingYet: TextureSource = { colour: null, normalMap: () => null, errorImage: () => null, items: () => null };
  const renderer: Renderer = new Renderer({
    canvas,
    source: nothingYet,
    scene: store.scene,
    onStatus: (next) => {
      status.setRenderer(next);
      lesson.showStatus(next);
      // No frame is coming for now: the student needs the editor to see why and to fix it.
      if (next.contextLost || (next.error && !next.fallback)) editor.load();
    },
    onFrame: () => {
      if (lab.firstFrameAt !== null) return;
      lab.firstFrameAt = performance.now();
      performance.mark('first-lit-frame');
      firstFrame();
      editor.load(); // the editor is not needed for the first picture: it loads once the cube is on screen
      registerOffline(status);
    },
  });
  made(renderer);
  lesson.compileNow();
  const first = await opening;
  const builtIn = first.set;
  const colourOf = new Map<MapSet, ImageBitmap>([[builtIn, first.colour]]);
  const source = (set: MapSet): TextureSource => ({
    colour: colourOf.get(set) ?? first.colour, // a map someone brought is shown on the current colour
    normalMap: (format) => set.normalMap(format),
    errorImage: (format) => set.errorImage(format),
    items: (mesh) => meshes.items(mesh),
  });
  status.setWorking(null);
  const lab: Lab = {
    renderer,
    scene: () => store.scene,
    setScene: (scene) => store.setScene(scene),
    maps: () => workbench.maps,
    firstFrameAt: null,
    editorReady: editor.ready,
    lesson,
    measure: async (options) => (await import('../measure/run')).measureCosts(lab, options),
    compareWithThree: async () => (await import('../measure/run')).measureAgainstThree(lab),
  };
  editor.onReady(() => (lab.editorReady = true));
  window.normalMapLab = lab;
  const workbench = new Workbench({
    client,
    builtIn,
    store,
    firstFrame: drawn,
    onAdopt: (set) => renderer.setSource(source(set)),
    // A frame only when something new is to be drawn: idle stays idle.
    onVariant: (_set, drawn) => {
      const { effects } = store.scene;
      const errorShown = effects.normalMap && effects.errorView;
      if (drawn === 'effort' || drawn === 'normal-map' || (drawn === 'error-image' && errorShown) || (drawn !== null && renderer.isWaiting)) renderer.requestFrame();
    },
  });
  store.subscribe(({ scene }, previous) => {
    renderer.setScene(scene);
    if (scene.map === previous.scene.map) return;
    // Another built-in map: shown once its colour and figures are in; the old one stays until then.
    const wanted = scene.map;
    builtIns.open(wanted).then(({ set, colour }) => {
      if (store.scene.map !== wanted) return;
      colourOf.set(set, colour);
      workbench.adopt(set);
    }).catch((error: unknown) => status.add({ kind: 'error', text: `The ${wanted} map could not be loaded: ${error instanceof Error ? error.message : String(error)}` }));
  });
  renderer.setSource(source(builtIn));
  bindControls(store, canvas);
  attachCostPanel((options) => lab.measure(options), (result) => {
    if (!result) return store.update((scene) => ({ ...scene, variant: undefined }));
    if (result.kind === 'texture' && workbench.maps.quality !== result.quality) workbench.setEffort(result.quality);
    store.update((scene) => ({ ...scene, mesh: result.mesh, effects: { ...scene.effects, ...result.effects }, maps: { left: result.format, right: null, divider: 0.5 }, variant: result.defines }));
  });
  bindMapInputs(canvas, (file) => void workbench.bring(file));
  const loupe = new Loupe({
    canvas,
    sides: () => {
      const formats = store.state.passes.map((pass) => pass.format).filter((format): format is NormalFormat => format !== null);
      const sides = formats.length > 1 ? ['Left', 'Right'] : [''];
      return formats.map((format, i) => ({ format, label: `${sides[i] ? `${sides[i]}: ` : ''}${NORMAL_FORMATS[format].label}` }));
    },
    read: (format, rect) => {
      try {
        return renderer.readRegion(rect, { maps: { left: format, right: null, divider: 0.5 } });
      } catch {
        return null; // a map still on its way: the next frame brings the loupe up to date
      }
    },
  });
  renderer.addEventListener('frame', () => {
    if (loupe.active) loupe.update();
  });
  lab.loupe = loupe;
  new ResizeObserver(() => renderer.requestFrame()).observe(canvas);
  workbench.render();
  // The numbers of what is on screen; the other formats wait for "Measure every format".
  workbench.requestShown(builtIn);
}

/** The file input and dropping a file on the cube both bring a map. */
function bindMapInputs(canvas: HTMLCanvasElement, bring: (file: File) => void): void {
  const fileInput = byId('map-file', HTMLInputElement);
  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    if (file) bring(file);
    fileInput.value = '';
  });
  const viewport = canvas.parentElement ?? canvas;
  viewport.addEventListener('dragover', (event) => event.preventDefault());
  viewport.addEventListener('drop', (event) => {
    event.preventDefault();
    const file = event.dataTransfer?.files[0];
    if (file) bring(file);
  });
}

/**
 * Offline after this visit: the service worker precaches the whole site (a no-op in `npm run
 * dev`). A new version waits until every tab of the lesson is closed, so nothing reloads under a student.
 */
function registerOffline(status: PageStatus): void {
  void import('virtual:pwa-register').then(({ registerSW }) => registerSW({
    immediate: true,
    onNeedRefresh: () => status.add({ kind: 'info', text: 'A newer version of the lesson is ready: it is used the next time the lesson is opened.' }),
    // Offline use is an extra (private windows and some browsers refuse service workers): say so quietly.
    onRegisterError: (error: unknown) => console.info(`The lesson will not work offline: ${error instanceof Error ? error.message : String(error)}`),
  }));
}

/**
 * The built-in maps, each opened once: its colour texture and its shipped figures fetched; its
 * textures and error pictures fetched when a view asks for them, never encoded
 * (src/workbench/map-set.ts). The encoder Worker is only for the other effort, RGBA8 (made from
 * the map's own generator) and "Measure every format".
 */
class BuiltInMaps {
  private readonly opened = new Map<BuiltInMapId, Promise<{ set: MapSet; colour: ImageBitmap }>>();

  /**
   * `errorPictures` says when the error pictures may be fetched: they are decoded on the main
   * thread and shown by the workbench's panel, so unless the view itself shows them they wait for
   * the first frame, which then does not wait for them.
   */
  constructor(private readonly client: EncoderClient, private readonly quality: () => 'fast' | 'high', private readonly errorPictures: () => Promise<void>) {}

  /** Opens a map; `formats` are fetched at once, beside the colour and the figures (the view needs them). */
  open(id: BuiltInMapId, formats: readonly NormalFormat[] = []): Promise<{ set: MapSet; colour: ImageBitmap }> {
    let opening = this.opened.get(id);
    if (!opening) {
      opening = this.load(id, formats);
      opening.catch(() => this.opened.delete(id)); // a failed fetch may be tried again
      this.opened.set(id, opening);
    }
    return opening;
  }

  private async load(id: BuiltInMapId, formats: readonly NormalFormat[]): Promise<{ set: MapSet; colour: ImageBitmap }> {
    const map = builtInMapById(id);
    const early = new Map<NormalFormat, Promise<Uint8Array>>();
    for (const format of formats) {
      const file = map.textures[format];
      if (!file) continue;
      const fetching = fetchAsset(file);
      fetching.catch(() => {}); // the map set reports it when it asks for this texture
      early.set(format, fetching);
    }
    const [colour, figuresBytes] = await Promise.all([loadColourTexture(map.colour), fetchAsset(map.figures)]);
    const figures = readFigures(JSON.parse(new TextDecoder().decode(figuresBytes)), { map: id });
    const set = new MapSet(this.client, {
      name: id,
      width: map.width,
      height: map.height,
      quality: this.quality(),
      // The exact surface, as `npm run assets` encodes it, for what is not shipped.
      file: () => Promise.resolve({ kind: 'built-in', id, name: id, width: map.width, height: map.height }),
      shipped: {
        figures,
        texture: (format) => {
          const fetched = early.get(format);
          early.delete(format); // once: a later request (after a failure) fetches again
          const file = map.textures[format];
          return fetched ?? (file ? fetchAsset(file) : null);
        },
        errorImage: (format) => this.errorPictures().then(() => fetchPixels(map.errorImage[format])),
      },
    });
    return { set, colour };
  }
}
