/**
 * The lesson page, assembled: the state from the link, the lesson panel and its editor, the
 * renderer, the controls, the workbench, the cost panel, the URL and the debugging handle.
 * Every change goes through the store; the renderer draws one frame per change.
 */
import { builtInMapById } from '../assets/manifest';
import { ContextUnavailableError } from '../gl/context';
import { language, LANGUAGES, onLanguage, setLanguage, type Language } from '../i18n/i18n';
import { phraseOf, type Phrase } from '../i18n/phrase';
import { loadLanguage, loadTexts } from '../i18n/table';
import { languageFrom, openingOf, stepById, STEPS } from '../lesson/steps';
import { loadPlace, whereToOpen } from '../exercise/resume';
import { loadProgress } from '../exercise/progress';
import { EXERCISES, modeFromQuery, type ExerciseMode } from '../exercise/starters';
import type { MeshEvent } from '../mesh/mesh-library';
import type { MeshName } from '../mesh/scene-meshes';
import type { Renderer, RendererStatus, StatusEvent } from '../scene/renderer';
import { defaultScene, REFERENCE_FORMAT, type Scene } from '../scene/scene';
import { isStopped } from '../measure/stopped';
import { attachCostPanel } from '../ui/cost-panel';
import { byId } from '../ui/dom';
import { ExercisePanel, type ModeHolder } from '../ui/exercise-panel';
import { EXERCISE_BOOK, exerciseTexts } from './exercise-book';
import { LessonPanel } from '../ui/lesson-panel';
import { translateDom } from '../ui/translate-dom';
import { onNotOffline } from '../load-assets';
import { openedBy, parseViewQuery } from '../ui/url-state';
import { renderLegend } from '../ui/workbench-panel';
import { bindBringing } from './bring';
import { bindControls } from './controls';
import { EditorLoader } from './editor-loader';
import { attachLoupe } from './loupe-readout';
import { openFirstMap, type FirstMap } from './first-picture';
import type { Lab } from './lab';
import { PageStatus } from '../ui/page-status';
import { Store } from './store';
import { syncUrl } from './url-sync';
import { bindTurntable } from './turntable';
import { attachDistancePanel } from '../ui/distance-panel';
import { Workbench } from './workbench';

/** The page's language: the link's `lang`, else the browser's preference (English unless it prefers Spanish). */
function languageOfLink(): Language {
  const asked = new URLSearchParams(location.search).get('lang');
  return LANGUAGES.includes(asked as Language) ? (asked as Language) : languageFrom(navigator.languages ?? [navigator.language]);
}

/**
 * One language for the whole page, set here before any panel renders: the markup's texts
 * (data-i18n), `<html lang>` and the URL follow every change; each panel re-renders its own
 * dynamic text on `onLanguage`.
 */
function startLanguage(): void {
  setLanguage(languageOfLink());
  const follow = () => {
    document.documentElement.lang = language();
    translateDom();
  };
  follow();
  onLanguage(follow);
}

/** src/editor/share.ts, loaded only for a link that carries a shader (it brings fflate). */
type ShareModule = typeof import('../editor/share');

/**
 * The state a link asks for, with what it asked for that could not be had (said once the page's
 * texts are in). Without `step=`, the step is where this browser left off, else the lesson's first
 * (src/exercise/resume.ts); the mode the link names wins over the one kept with that step.
 */
function fromLink(): { scene: Scene; step: ReturnType<typeof stepById> & object; mode: ExerciseMode; problems: Phrase[] } {
  const parsed = parseViewQuery(location.search);
  const problems = [...parsed.problems];
  const ids = STEPS.map((step) => step.id);
  const exercises = EXERCISES.map((exercise) => exercise.step.id);
  const where = whereToOpen(location.search, location.hash, loadPlace(ids), loadProgress(exercises).progress, ids, exercises);
  const step = stepById(where.step)!;
  if (parsed.step !== null && !stepById(parsed.step)) problems.push({ key: 'link.notStep' });
  // A step opens on its own view (camera, light, map, effects, maps) except what the link names.
  const scene: Scene = {
    ...defaultScene(),
    mesh: parsed.mesh,
    differenceScale: parsed.differenceScale,
    device: parsed.device,
    debug: parsed.debug,
    ...(parsed.level ? { level: parsed.level } : {}),
    ...(parsed.anisotropy ? { anisotropy: parsed.anisotropy } : {}),
    ...openedBy(parsed, openingOf(step)),
  };
  return { scene, step, mode: modeFromQuery(location.search) ?? where.mode ?? 'solution', problems };
}

/** The shader a link's hash carries, or why it cannot be read. */
function sharedFromLink(share: ShareModule | 'unavailable' | null): { sharedText: string | null; shareProblem: Phrase | null } {
  let sharedText: string | null = null;
  let shareProblem: Phrase | null = null;
  if (share === 'unavailable') shareProblem = { key: 'editor.share.unreadable' };
  else if (share) {
    try {
      sharedText = share.decodeShare(location.hash);
    } catch (error) {
      shareProblem = error instanceof share.ShareError ? error.phrase : { key: 'editor.share.unreadable' };
    }
  }
  return { sharedText, shareProblem };
}

/**
 * Starts the page: the first picture is made at once (./first-picture.ts); the page's texts in
 * its language (and, for a link with a hash, the module that reads shared shaders: fflate's
 * inflate) travel meanwhile, and the page is built when they are in and the picture is drawn.
 */
export function startLesson(): void {
  // The start's milestones, read by `npm run bench:startup` (performance marks, nothing else).
  performance.mark('lab:start');
  // The texts (and, for a link with a hash, the share reader) are asked for first; the page is
  // built with them, after the first picture. The GL context is made next, before the browser's
  // first paint of the page: the GPU process does both, and the context would wait behind it.
  const hashed = location.hash.replace(/^#/, '') !== '';
  const share = hashed ? import('../editor/share').catch(() => 'unavailable' as const) : Promise.resolve(null);
  const texts = loadLanguage(languageOfLink());
  const store = new Store(defaultScene());
  const link = fromLink();
  store.setScene(link.scene);
  // The exercise or the worked example (?mode=…): the lesson panel's texts follow it.
  const mode: ModeHolder = { current: link.mode };
  const stepTexts = exerciseTexts(mode);
  // The step's text, as saved or its own, draws the first picture; a shared text is read with the page.
  const step = link.step;
  // Its comments come with the page's texts: the template (the same code, markers for comments)
  // builds the same programs, which the programs' cache keys on the code alone.
  const early = hashed
    ? null
    : {
        fragment: { name: step.file, source: stepTexts.load(step) ?? stepTexts.template(step) },
        fallback: { name: step.file, source: stepTexts.template(step) },
      };
  const first = openFirstMap(store, early);
  // The page is built after the first picture (its panels would hold the thread the picture needs),
  // or at once when the map cannot come, and a second at the latest.
  const pictureFirst = first.drawsEarly
    ? Promise.race([
        first.firstFrame,
        first.opening.then(
          () => new Promise<void>(() => {}),
          () => undefined,
        ),
        new Promise<void>((resolve) => setTimeout(resolve, 1000)),
      ])
    : null;
  // A link that names a device (dev=) brings the device's sentences with the page's texts.
  const deviceTexts = link.scene.device ? loadTexts('profiles') : null;
  void Promise.all([share, texts, pictureFirst, deviceTexts]).then(([module]) =>
    startWith(store, { ...link, ...sharedFromLink(module), mode, texts: stepTexts }, first),
  );
}

function startWith(
  store: Store,
  link: Omit<ReturnType<typeof fromLink>, 'mode'> &
    ReturnType<typeof sharedFromLink> & { mode: ModeHolder; texts: ReturnType<typeof exerciseTexts> },
  first: FirstMap,
): void {
  performance.mark('lab:texts');
  startLanguage();
  const status = new PageStatus(() => store.state.passes.map((pass) => pass.format));
  for (const phrase of link.problems) status.add({ kind: 'warning', phrase });
  /** The renderer once it exists; 'none' when this browser has no WebGL2. */
  let renderer: Renderer | 'none' | null = null;
  const { mode, texts } = link;
  const lesson = new LessonPanel({
    step: link.step,
    sharedText: link.sharedText,
    texts,
    // The step's opening view; the overlay and the normal transform stay as the student left them.
    onStep: (step) => {
      store.update((scene) => ({
        ...scene,
        ...openingOf(step),
        effects: { ...scene.effects, ...step.effects, mistake: false },
        variant: undefined,
      }));
      exercise.showStep(step);
    },
    onCompile: (step, text) => {
      if (renderer === 'none') return 'no-webgl2';
      // What draws while the text does not build: the mode's own text (the starter, or the step's shader).
      return (
        renderer?.shader.set({ name: step.file, source: text }, { name: step.file, source: texts.original(step, language()) }) ??
        'context-lost'
      );
    },
  });
  if (link.shareProblem) lesson.addNote({ kind: 'warning', phrase: { key: 'lesson.sharedProblem', vars: { problem: link.shareProblem } } });
  const exercise = new ExercisePanel({ lesson, book: EXERCISE_BOOK, mode, onMode: () => url.now() });
  // Offline, a view whose files never came to this device: said for the step, beside the file's own failure.
  onNotOffline(() => {
    const { text } = lesson.currentStep();
    status.add({ kind: 'warning', phrase: { key: 'offline.stepNotYet', vars: { step: { es: text.es.title, en: text.en.title } } } });
  });
  const url = syncUrl(store, () => ({ step: lesson.currentStep(), language: language(), mode: mode.current }));
  onLanguage(() => url.now()); // the link keeps the language
  url.now(); // the address names the step it opened, so that a copy of it opens the same
  const editor = new EditorLoader(lesson);
  renderLegend(byId('legend-bar', HTMLDivElement), byId('legend-ticks', HTMLDivElement));
  status.setWorking({ key: 'page.loading' });

  startRenderer(store, status, lesson, editor, first, exercise, (made) => (renderer = made)).catch((error: unknown) => {
    status.setWorking(null);
    if (error instanceof ContextUnavailableError) {
      renderer = 'none';
      exercise.attach('none');
      status.add({ kind: 'error', phrase: { key: 'page.noWebGL2' } });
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
      status.add({ kind: 'error', phrase: phraseOf(error) });
    }
    lesson.compileNow();
    editor.load();
  });
}

/** Makes the renderer (handed to `made` at once, before the first compile), waits for the first map and wires the page to it. */
async function startRenderer(
  store: Store,
  status: PageStatus,
  lesson: LessonPanel,
  editor: EditorLoader,
  firstMap: FirstMap,
  exercise: ExercisePanel,
  made: (renderer: Renderer) => void,
): Promise<void> {
  const canvas = byId('view', HTMLCanvasElement);
  const { client, builtIns, opening, deferred, meshes, colourOf, sourceOf: source } = firstMap;
  if (firstMap.renderer instanceof Error) throw firstMap.renderer;
  const renderer = firstMap.renderer;
  const meshFailed = (name: MeshName, error: Error) =>
    status.add({
      kind: 'error',
      phrase: { key: 'page.meshFailed', vars: { mesh: { key: `controls.mesh.${name}` }, reason: phraseOf(error) } },
    });
  for (const { name, error } of meshes.failures) meshFailed(name, error); // before the page could say them
  meshes.addEventListener('mesh', (event) => {
    const { name, error } = event as MeshEvent;
    if (error) meshFailed(name, error);
  });
  const showStatus = (next: Readonly<RendererStatus>) => {
    status.setRenderer(next);
    lesson.showStatus(next);
    // No frame is coming for now: the student needs the editor to see why and to fix it.
    if (next.contextLost || (next.error && !next.fallback)) editor.load();
  };
  renderer.addEventListener('status', (event) => showStatus((event as StatusEvent).status));
  // What the renderer said while the page was being built (a lost context, a first frame's warnings) is said now.
  if (renderer.currentStatus.contextLost || renderer.stats.frames > 0) showStatus(renderer.currentStatus);
  made(renderer);
  lesson.compileNow();
  performance.mark('lab:programs');
  const first = await opening;
  performance.mark('lab:map');
  const builtIn = first.set;
  status.setWorking(null);
  const lab: Lab = {
    renderer,
    scene: () => store.scene,
    setScene: (scene) => store.setScene(scene),
    maps: () => workbench.maps,
    firstFrameAt: null,
    editorReady: editor.ready,
    keptLengths: firstMap.keptLengths.counts,
    lesson,
    exercise,
    measure: async (options) => {
      const [run] = await Promise.all([import('../measure/run'), loadTexts('cost')]);
      return run.measureCosts(lab, options);
    },
    measureHighlight: async (setup, cases) => {
      const module = await import('../measure/highlight-aliasing');
      // Every map it draws made and uploadable first (RGBA8 goes up through the CPU decoders' module).
      await module.mapsMade(workbench.maps, [module.TRUTH_FORMAT, ...cases.map((c) => c.format)]);
      // Toksvig's kept length too: it is made in a Worker, and an off-screen frame does not wait.
      const reference = workbench.maps.normalMap(REFERENCE_FORMAT);
      if (reference) await firstMap.keptLengths.whenMade(reference);
      await renderer.offscreen.lend((gpu) => gpu.textures.loadDecoders());
      return module.measureHighlight((options) => renderer.offscreen.readFloat(options), setup, cases);
    },
    compareWithThree: async () => (await import('../measure/run')).measureAgainstThree(lab),
    compareModelWithThree: async (glb) => (await import('../measure/three-model')).compareModelWithThree(renderer, store.scene, glb),
  };
  editor.onReady(() => (lab.editorReady = true));
  window.normalMapLab = lab;
  // The page's part of the first frame, whenever it came, before the page was built or after.
  void firstMap.firstFrame.then((at) => {
    lab.firstFrameAt = at;
    editor.load(); // the editor is not needed for the first picture: it loads once the cube is on screen
    // Offline use (the service worker and its control) comes after the first picture, as a chunk of its own.
    void import('./offline').then(
      ({ startOffline }) => startOffline(status),
      () => {},
    );
  });
  // The formats menus' words, written again when the workbench's slots change (the controls are bound below).
  const formatMenus = { rename: () => {} };
  const workbench = new Workbench({
    client,
    builtIn,
    store,
    firstFrame: deferred,
    onAdopt: (set) => {
      renderer.setSource(source(set));
      formatMenus.rename();
    },
    lendGPU: (use) => renderer.offscreen.lend((gpu) => use(gpu)),
    setColour: (set, colour) => colourOf.set(set, colour),
    onBrought: (set, file) => bringing.mapBrought(set, file),
    // A frame only when something new is to be drawn: idle stays idle.
    onVariant: (_set, drawn) => {
      formatMenus.rename(); // a slot may now hold a brought file (a Basis file in ASTC's place)
      const { effects } = store.scene;
      const errorShown = effects.normalMap && effects.errorView;
      if (drawn === 'effort' || drawn === 'normal-map' || (drawn === 'error-image' && errorShown) || (drawn !== null && renderer.isWaiting))
        renderer.requestFrame();
    },
  });
  status.nameSides((format) => workbench.maps.variant(format)?.label);
  exercise.attach(renderer, (format) => workbench.maps.request(format));
  store.subscribe(({ scene }, previous) => {
    renderer.setScene(scene);
    if (scene.map === previous.scene.map) return;
    // Another built-in map: shown once its colour and figures are in; the old one stays until then.
    const wanted = scene.map;
    builtIns
      .open(wanted)
      .then(({ set, colour }) => {
        if (store.scene.map !== wanted) return;
        colourOf.set(set, colour);
        workbench.adopt(set);
      })
      .catch((error: unknown) =>
        status.add({
          kind: 'error',
          phrase: { key: 'page.mapFailed', vars: { map: builtInMapById(wanted).label, reason: phraseOf(error) } },
        }),
      );
  });
  if (!firstMap.drawsEarly) renderer.setSource(source(builtIn));
  const bringing = bindBringing({ canvas, store, meshes, renderer, workbench });
  lab.bring = (files) => bringing.bring(files);
  const { renameFormats } = bindControls(store, canvas, {
    tangentSources: (mesh) => bringing.tangentSources(mesh),
    modelNormalScale: () => bringing.modelNormalScale(),
    // The most anisotropic filtering the context allows (0: none, or no context now).
    maxAnisotropy: () => renderer.offscreen.lend((gpu) => gpu.maxAnisotropy) ?? 0,
    shader: renderer.shader,
    formatName: (format) => workbench.maps.variant(format)?.label,
    levelCount: (format) => workbench.maps.variant(format)?.image.levels.length,
  });
  formatMenus.rename = renameFormats;
  const turntable = bindTurntable(store);
  attachDistancePanel({ update: (change) => store.update(change), turn: () => turntable.start() });
  attachCostPanel({
    measure: (options) => lab.measure(options),
    show: (result) => {
      if (!result) return store.update((scene) => ({ ...scene, variant: undefined }));
      if (result.kind === 'texture' && workbench.maps.quality !== result.quality) workbench.setEffort(result.quality);
      store.update((scene) => ({
        ...scene,
        mesh: result.mesh,
        effects: { ...scene.effects, ...result.effects },
        maps: { left: result.format, right: null, divider: 0.5 },
        variant: result.defines,
      }));
    },
    isStopped,
    report: () => import('../measure/report'),
  });
  const loupe = attachLoupe(store, renderer, canvas);
  lab.loupe = loupe;
  new ResizeObserver(() => renderer.requestFrame()).observe(canvas);
  workbench.render();
  // The numbers of what is on screen; the other formats wait for "Measure every format".
  workbench.requestShown(builtIn);
}
