/**
 * The first picture, before the page (docs/architecture.md, flow 0): what it needs is asked for
 * and made at once — the map's files, the renderer and its GL context, its programs — and the
 * built-in maps, each opened once (`BuiltInMaps`). `lesson-app.ts` builds the page after it.
 */
import { readFigures } from '../assets/figures';
import { builtInMapById, type BuiltInMapId } from '../assets/manifest';
import { fetchAsset, fetchPixels, loadColourTexture } from '../load-assets';
import { KeptLengths } from './kept-lengths';
import { MeshLibrary, type MeshEvent } from '../mesh/mesh-library';
import { Renderer, type TextureSource } from '../scene/renderer';
import type { ShaderFile } from '../shader/lesson-shaders';
import type { NormalFormat } from '../texture/normal-formats/registry';
import { byId } from '../ui/dom';
import { EncoderClient, helperCount } from '../workbench/encoder-client';
import { MapSet } from '../workbench/map-set';
import type { Store } from './store';

/**
 * The first map, being opened, and the moments of the first picture, one promise each:
 * `opening` (the map's set and colour are in), `firstFrame` (the first frame is drawn) and
 * `deferred` (what may wait for the first picture may start now).
 */
export interface FirstMap {
  client: EncoderClient;
  builtIns: BuiltInMaps;
  opening: Promise<{ set: MapSet; colour: ImageBitmap }>;
  /** When the first frame was drawn (ms from navigation, the 'first-lit-frame' mark's own time); pending until it is. */
  firstFrame: Promise<number>;
  /** The first frame, or five seconds after the start at the latest: a frame that never comes holds nothing back. */
  deferred: Promise<void>;
  /** The renderer, made at once (its GL context takes a while to make), or why it could not be. */
  renderer: Renderer | Error;
  /** The scene's meshes; a failure before the page is built is kept in `failures` for the page to say. */
  meshes: MeshLibrary;
  /** Each map's colour texture: the built-in ones' own. */
  colourOf: Map<MapSet, ImageBitmap>;
  /** What the renderer draws a map set with, once the first map is in. */
  sourceOf: (set: MapSet) => TextureSource;
  /** Toksvig's kept-length textures, made in a Worker (the sources' normalLength). */
  keptLengths: KeptLengths;
  /** Whether the first map was handed to the renderer before the page was built. */
  drawsEarly: boolean;
}

/**
 * What the first picture needs is asked for at once — the map's colour, its figures and the
 * textures on screen — and the renderer and its GL context are made, all before the page builds
 * anything else (its texts may still be on their way). With `early` (the step's text, known
 * without the page: every link but a shared shader's) its programs start compiling at once and
 * the first map goes to the renderer as soon as it is in, so the first picture waits for
 * nothing but the context, its files and its programs; the page's panels are built after it.
 */
export function openFirstMap(store: Store, early: { fragment: ShaderFile; fallback: ShaderFile } | null): FirstMap {
  // The map's Worker and one helper per core (capped), which share out each encode.
  const client = new EncoderClient(() => new Worker(new URL('../workbench/encode-worker.ts', import.meta.url), { type: 'module' }), {
    helpers: helperCount(navigator.hardwareConcurrency),
  });
  let drawnAt: (at: number) => void = () => {};
  const firstFrame = new Promise<number>((resolve) => (drawnAt = resolve));
  const deferred = Promise.race([firstFrame.then(() => undefined), new Promise<void>((resolve) => setTimeout(resolve, 5000))]);
  // The error pictures wait for the first frame, unless that frame shows them (the error view).
  const errorPictures = () => (store.state.passes.some((pass) => pass.reads.errorImage) ? Promise.resolve() : deferred);
  const builtIns = new BuiltInMaps(client, () => byId('quality', HTMLSelectElement).value as 'fast' | 'high', errorPictures);
  const shownFormats = store.state.passes.map((pass) => pass.format).filter((format): format is NormalFormat => format !== null);
  const opening = builtIns.open(store.scene.map, shownFormats);
  opening.catch(() => {}); // awaited by startRenderer; this only keeps an early failure from being reported twice
  const meshes = new MeshLibrary();
  const colourOf = new Map<MapSet, ImageBitmap>();
  let firstColour: ImageBitmap | null = null;
  // Toksvig's kept length, made in a Worker of its own; its arrival asks for a frame.
  const keptLengths = new KeptLengths(() => {
    if (renderer instanceof Renderer) renderer.requestFrame();
  });
  const sourceOf = (set: MapSet): TextureSource => ({
    colour: colourOf.get(set) ?? firstColour, // a map someone brought is shown on the current colour
    normalMap: (format) => set.normalMap(format),
    errorImage: (format) => set.errorImage(format),
    items: (mesh) => meshes.items(mesh),
    normalLength: (map) => keptLengths.of(map),
  });
  /** Until the map is in: nothing to draw with, so no frame. */
  const nothingYet: TextureSource = { colour: null, normalMap: () => null, errorImage: () => null, items: () => null };
  let renderer: Renderer | Error;
  try {
    const made = new Renderer({ canvas: byId('view', HTMLCanvasElement), source: nothingYet, scene: store.scene });
    // The handle's time is the mark's, so that both say the same instant.
    made.addEventListener('frame', () => drawnAt(performance.mark('first-lit-frame').startTime), { once: true });
    // A mesh that came is drawn (one that failed is said by the page).
    meshes.addEventListener('mesh', (event) => {
      if (!(event as MeshEvent).error) made.requestFrame();
    });
    renderer = made;
  } catch (error) {
    renderer = error instanceof Error ? error : new Error(String(error)); // said once the page can say it
  }
  performance.mark('lab:context');
  opening.then(
    ({ set, colour }) => {
      colourOf.set(set, colour);
      firstColour = colour;
    },
    () => {},
  );
  const drawsEarly = early !== null && !(renderer instanceof Error);
  if (early && !(renderer instanceof Error)) {
    const made = renderer;
    made.shader.use(early.fragment, early.fallback);
    meshes.items(store.scene.mesh); // its vertices are made (or fetched) meanwhile
    opening.then(
      ({ set }) => {
        // What is on screen is asked for now (the workbench asks again once it is built: a no-op),
        // and each piece that comes asks for the frame while that frame still waits for one.
        for (const format of shownFormats) set.request(format);
        const untilDrawn = () => {
          if (made.isWaiting) made.requestFrame();
        };
        set.addEventListener('change', untilDrawn);
        void firstFrame.then(() => set.removeEventListener('change', untilDrawn));
        made.setSource(sourceOf(set));
      },
      () => {},
    );
  }
  return { client, builtIns, opening, firstFrame, deferred, renderer, meshes, colourOf, sourceOf, keptLengths, drawsEarly };
}

/**
 * The built-in maps, each opened once: its colour texture and its shipped figures fetched; its
 * textures and error pictures fetched when a view asks for them, never encoded
 * (src/workbench/map-set.ts). The encoder Worker is only for the other effort, RGBA8 (made from
 * the map's own generator) and "Measure every format".
 */
export class BuiltInMaps {
  private readonly opened = new Map<BuiltInMapId, Promise<{ set: MapSet; colour: ImageBitmap }>>();

  /**
   * `errorPictures` says when the error pictures may be fetched: they are decoded on the main
   * thread and shown by the workbench's panel, so unless the view itself shows them they wait for
   * the first frame, which then does not wait for them.
   */
  constructor(
    private readonly client: EncoderClient,
    private readonly quality: () => 'fast' | 'high',
    private readonly errorPictures: () => Promise<void>,
  ) {}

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
        basis: (codec) => fetchAsset(map.basis[codec]),
      },
    });
    return { set, colour };
  }
}
