/**
 * The workbench controller: which map set is drawn (the built-in one, or one the user brought
 * and that has been adopted), bringing a map (read, encoded, adopted), the effort, "measure
 * every format", Cancel, and the workbench's part of the page (numbers, tilt table, error
 * pictures, the work line and its messages, the profile table once its panel is opened, and
 * for a brought map the guess of its green convention with the switch that turns it over). A working state shows only while its work runs;
 * when it ends, is cancelled or fails, the messages say so once.
 */
import { onLanguage, t } from '../i18n/i18n';
import { phraseOf, say } from '../i18n/phrase';
import { loadTexts } from '../i18n/table';
import { planDifference, planPasses, REFERENCE_FORMAT, type Pass } from '../scene/scene';
import { NORMAL_FORMAT_NAMES, type EncodeQuality, type NormalFormat } from '../texture/normal-formats/registry';
import { byId, showMessages } from '../ui/dom';
import { formatLabel, said, type Note } from '../ui/messages';
import { drawErrorPicture, gainSentence, renderNumbers, renderTilt, sideLabel } from '../ui/workbench-panel';
import { EncodeCancelled } from '../texture/encode-cancelled';
import type { EncoderClient } from '../workbench/encoder-client';
import { MapSet, type MapSetChange } from '../workbench/map-set';
import type { SourceFile } from '../workbench/protocol';
import type { Repairs } from '../workbench/repairs';
import type { GreenSwitch } from '../ui/green-switch';
import { SideLabel } from '../ui/side-label';
import type { LendGPU } from './gpu-file';
import type { Store } from './store';

export interface WorkbenchOptions {
  client: EncoderClient;
  builtIn: MapSet;
  store: Store;
  /** The set to draw changed (a map was adopted): the renderer takes its textures. */
  onAdopt(set: MapSet): void;
  /** Something of the current set changed: `drawn` says what a frame would draw differently ('effort': the effort changed). */
  onVariant(set: MapSet, drawn: MapSetChange['drawn'] | 'effort'): void;
  /** A map someone brought is read (its set has the doctor's findings), with the file it came from. */
  onBrought?(set: MapSet, file: File): void;
  /** A brought map's colour texture (a model's base colour): what the renderer draws that set with. */
  setColour?(set: MapSet, colour: ImageBitmap): void;
  /** The renderer's GL objects, to decode an ASTC or BC7 file someone brings (src/app/gpu-file.ts). */
  lendGPU?: LendGPU;
  /**
   * Settles with the page's first frame: until then the panel (tables, pictures, tens of
   * milliseconds of DOM work below the cube) is rendered once, right after it, not before it.
   */
  firstFrame?: Promise<void>;
}

export class Workbench {
  private current: MapSet;
  /** A map someone brought: being read (`opening`), then encoded (`incoming`) until adopted. */
  private opening: string | null = null;
  private incoming: MapSet | null = null;
  private notes: Note[] = [];
  private readonly work = byId('work', HTMLDivElement);
  private readonly progress = byId('progress', HTMLProgressElement);
  private readonly workLabel = byId('work-label', HTMLSpanElement);
  private readonly effort = byId('quality', HTMLSelectElement);
  private readonly labels = {
    left: new SideLabel(byId('label-left', HTMLParagraphElement), 'left'),
    right: new SideLabel(byId('label-right', HTMLParagraphElement), 'right'),
  };

  /** The profile table's view and its numbers, loaded when its panel is first opened (src/ui/profile-table.ts, src/workbench/profiles.ts). */
  private profileTable: { view: typeof import('../ui/profile-table'); numbers: typeof import('../workbench/profiles') } | null = null;
  private readonly profilesPanel = byId('profiles-panel', HTMLDetailsElement);
  /** The guess of a brought map's green convention and its switch, loaded with the first map brought. */
  private green: Promise<GreenSwitch> | null = null;
  /** The colour each brought file was shown on, when it came with one. */
  private readonly colours = new WeakMap<File, ImageBitmap>();
  /** The Basis Universal encodes (src/app/workbench-basis.ts), loaded with the first one asked for. */
  private basis: import('./workbench-basis').BasisEncodes | null = null;
  private readonly basisSave = byId('basis-save', HTMLButtonElement);
  private readonly basisShipped = byId('basis-shipped', HTMLButtonElement);
  private readonly basisCodec = byId('basis-codec', HTMLSelectElement);
  /** The doctor's repairs asked for each brought file, kept when the same file is brought again. */
  private readonly repairs = new WeakMap<File, Repairs>();

  /** Whether render() waits for the first frame, and whether a render was asked for meanwhile. */
  private held: boolean;
  private renderWanted = false;

  constructor(private readonly options: WorkbenchOptions) {
    this.held = options.firstFrame !== undefined;
    void options.firstFrame?.then(() => {
      this.held = false;
      if (this.renderWanted) this.render();
    });
    this.current = options.builtIn;
    this.watch(options.builtIn);
    options.store.subscribe(() => {
      this.requestShown(this.incoming ?? this.current);
      this.render();
    });
    this.effort.addEventListener('change', () => this.setEffort(this.effort.value as EncodeQuality));
    // Measuring is encoding here, timed: even the shipped variants are made again.
    byId('measure-all', HTMLButtonElement).addEventListener('click', () =>
      NORMAL_FORMAT_NAMES.forEach((format) => this.current.measure(format)),
    );
    byId('cancel', HTMLButtonElement).addEventListener('click', () => this.cancel());
    byId('basis-encode', HTMLButtonElement).addEventListener('click', () => void this.encodeBasis(false));
    this.basisShipped.addEventListener('click', () => void this.encodeBasis(true));
    this.basisCodec.addEventListener('change', () => this.render()); // the labels name the codec
    this.basisSave.addEventListener('click', () => this.basis?.save());
    this.profilesPanel.addEventListener('toggle', () => {
      if (!this.profilesPanel.open || this.profileTable) return;
      void Promise.all([import('../ui/profile-table'), import('../workbench/profiles'), loadTexts('profiles')]).then(([view, numbers]) => {
        this.profileTable = { view, numbers };
        this.render();
      });
    });
    onLanguage(() => this.render());
  }

  get maps(): MapSet {
    return this.current;
  }

  /** The effort the page asks for: the select's. */
  get quality(): EncodeQuality {
    return this.effort.value as EncodeQuality;
  }

  /** Changes the effort of what is drawn (and of what is encoded from now on). */
  setEffort(quality: EncodeQuality): void {
    this.effort.value = quality;
    this.current.setQuality(quality);
    this.requestShown(this.current);
    this.options.onVariant(this.current, 'effort');
  }

  /** What is on screen is asked for: the variants the passes draw, at the current effort. */
  requestShown(set: MapSet, passes: readonly Pass[] = this.options.store.state.passes): void {
    for (const pass of passes) if (pass.format) set.request(pass.format);
    // The difference view compares every side with the uncompressed map: that one is on screen too.
    const { scene } = this.options.store;
    if (planDifference(scene)) set.request(REFERENCE_FORMAT);
    // Toksvig's kept length is made from the uncompressed map, whichever map a side shows.
    if (passes.some((pass) => pass.reads.normalLength)) set.request(REFERENCE_FORMAT);
    // A debug channel: the lit picture's maps still come (the loupe's numbers read them, and the picture is back at once).
    if (scene.debug)
      for (const pass of planPasses({ ...scene, debug: null })) {
        if (pass.format) set.request(pass.format);
        if (pass.reads.normalLength) set.request(REFERENCE_FORMAT);
      }
  }

  /**
   * Reads, encodes and then shows a map someone brought; the maps on screen stay until it is
   * ready. `colour`: what it is shown on (a model's base colour), else the current colour.
   */
  async bring(file: File, colour?: ImageBitmap, repairs?: Repairs): Promise<void> {
    // The green switch and the doctor's fixes bring the same file again: on the same colour, with the repairs asked so far.
    if (colour) this.colours.set(file, colour);
    colour ??= this.colours.get(file);
    const repaired = { ...this.repairs.get(file), ...repairs };
    this.repairs.set(file, repaired);
    void loadTexts('files'); // what the readers may have to say about this file
    void loadTexts('profiles'); // and the guess of its green convention
    // The switch brings the same map again, its green turned over (or back); the maps on screen stay meanwhile.
    this.green ??= import('../ui/green-switch').then((module) => new module.GreenSwitch((again) => void this.bring(again)));
    this.notes = [];
    this.incoming?.cancel();
    this.incoming = null;
    this.opening = file.name;
    this.render();
    const isTexture = /\.(dds|ktx2|astc)$/i.test(file.name);
    try {
      const bytes = await file.arrayBuffer();
      if (isTexture && (await this.bringGPUFile(file.name, new Uint8Array(bytes)))) return;
      const green = await this.green;
      green.show(file); // another file: its own guess, once read
      const source: SourceFile = {
        kind: isTexture ? 'dds' : 'image',
        name: file.name,
        bytes,
        flipGreen: green.flipFor(file),
        repairs: repaired,
      };
      const set = await MapSet.open(this.options.client, { name: file.name, file: source, quality: this.quality });
      if (this.opening !== file.name) return; // cancelled, or another file came since
      if (colour) this.options.setColour?.(set, colour);
      this.options.onBrought?.(set, file);
      green.show(file, set.green);
      this.incoming = set;
      this.watch(set);
      this.requestShown(set);
    } catch (error) {
      if (!(error instanceof EncodeCancelled)) {
        this.note({ kind: 'error', phrase: { key: 'workbench.bringFailed', vars: { name: file.name, reason: phraseOf(error) } } });
      }
    } finally {
      if (this.opening === file.name) this.opening = null;
      this.render();
    }
  }

  /**
   * An ASTC or BC7 file: read here, decoded by the GPU and measured as the current map's variant
   * of its format, which then shows on the right (src/app/gpu-file.ts, loaded now); a Basis
   * Universal file likewise, once transcoded (src/app/basis-file.ts). False for any other
   * texture file: the Worker reads those.
   */
  private async bringGPUFile(name: string, bytes: Uint8Array): Promise<boolean> {
    const [gpuFile] = await Promise.all([import('./gpu-file'), loadTexts('files')]);
    const lend = this.options.lendGPU ?? (() => null);
    const set = this.current;
    // A Basis Universal KTX2: transcoded by three.js's transcoder first (src/app/basis-file.ts, loaded with the first one).
    const brought = gpuFile.isBasisKTX2(bytes)
      ? await (await import('./basis-file')).bringBasisFile(bytes, name, set, lend)
      : await gpuFile.bringGPUFile(bytes, name, set, lend);
    if (!brought) return false;
    if (this.opening !== name || this.current !== set) return true; // cancelled, or another map came since
    const { maps } = this.options.store.scene;
    if (maps.left !== brought.format && maps.right !== brought.format) {
      this.options.store.update((scene) => ({ ...scene, maps: { ...scene.maps, right: brought.format } }));
    }
    this.note({ kind: 'info', phrase: brought.note });
    return true;
  }

  /** Shows another built-in map's set (a choice in the map list): at once, as it has its figures. */
  adopt(set: MapSet): void {
    if (set === this.current) return;
    this.incoming?.cancel();
    this.incoming = null;
    this.opening = null;
    void this.green?.then((green) => green.show(null)); // a built-in map: OpenGL-style, nothing to guess
    if (!this.watched.has(set)) this.watch(set);
    set.setQuality(this.quality);
    this.current = set;
    this.options.onAdopt(set);
    this.requestShown(set);
    this.render();
  }

  /**
   * Encodes the map on screen as Basis Universal in the codec chosen, then reads it back and
   * measures it; `shipped`: measures the built-in map's own file in that codec (basisu's) instead.
   */
  private async encodeBasis(shipped: boolean): Promise<void> {
    const codec = this.basisCodec.value === 'etc1s' ? 'etc1s' : 'uastc';
    void loadTexts('files'); // the measured file's note, and the reader's refusals
    if (!this.basis) {
      const { BasisEncodes } = await import('./workbench-basis');
      this.basis ??= new BasisEncodes({
        lend: this.options.lendGPU ?? (() => null),
        note: (kind, phrase) => this.note({ kind, phrase }),
        shown: (set, format) => {
          if (set !== this.current) return;
          const { maps } = this.options.store.scene;
          if (maps.left !== format && maps.right !== format)
            this.options.store.update((scene) => ({ ...scene, maps: { ...scene.maps, right: format } }));
        },
        changed: () => this.render(),
      });
    }
    this.notes = [];
    if (shipped) await this.basis.bringShipped(this.current, codec);
    else await this.basis.encode(this.current, codec);
  }

  /** Stops whatever the bar shows: a Basis encode, or a map being brought and the current maps' measurements. */
  cancel(): void {
    if (this.basis?.cancel()) return;
    const name = this.incoming?.name ?? this.opening;
    this.incoming?.cancel();
    this.current.cancel();
    this.options.client.cancel(); // also a file still being read
    if (name) this.note({ kind: 'info', phrase: { key: 'workbench.cancelledFile', vars: { name } } });
    else this.note({ kind: 'info', phrase: { key: 'workbench.cancelledMeasure', vars: { name: this.current.name } } });
    this.incoming = null;
    this.opening = null;
    this.render();
  }

  private note(note: Note): void {
    // A refusal is worded by the file readers' texts, loaded with the first one (then said again).
    if (note.kind === 'error') void loadTexts('files');
    if (!this.notes.some((known) => say(known.phrase) === say(note.phrase))) this.notes = [...this.notes, note];
  }

  private readonly watched = new WeakSet<MapSet>();

  private watch(set: MapSet): void {
    this.watched.add(set);
    set.addEventListener('change', (event) => {
      if (set === this.current) this.options.onVariant(set, (event as CustomEvent<MapSetChange>).detail.drawn);
      for (const format of NORMAL_FORMAT_NAMES) {
        const failure = set.failurePhrase(format);
        if (failure)
          this.note({
            kind: 'error',
            phrase: { key: 'workbench.failure', vars: { format: { key: `format.${format}` }, name: set.name, reason: failure } },
          });
      }
      if (set === this.incoming) this.adoptIfReady(set);
      this.render();
    });
  }

  /** A map someone brought replaces the current one once both sides' formats are made. */
  private adoptIfReady(set: MapSet): void {
    // ASTC is astcenc's (the page has no ASTC encoder): a map brought without it shows RGBA8 on
    // that side until its .astc file is brought too; the failure note says why.
    const { maps } = this.options.store.scene;
    if ((maps.left === 'astc' || maps.right === 'astc') && set.failure('astc')) {
      const other = (format: NormalFormat | null) => (format === 'astc' ? REFERENCE_FORMAT : format);
      this.options.store.update((scene) => ({
        ...scene,
        maps: { ...scene.maps, left: other(scene.maps.left)!, right: other(scene.maps.right) },
      }));
      return this.adoptIfReady(set); // the store has asked for what is now on screen
    }
    const wanted = this.options.store.state.passes.map((pass) => pass.format).filter((f): f is NormalFormat => f !== null);
    if (planDifference(this.options.store.scene)) wanted.push(REFERENCE_FORMAT);
    if (this.options.store.state.passes.some((pass) => pass.reads.normalLength)) wanted.push(REFERENCE_FORMAT);
    if (wanted.some((format) => set.failure(format))) {
      this.incoming = null;
      this.note({ kind: 'error', phrase: { key: 'workbench.notEncoded', vars: { name: set.name } } });
      return;
    }
    if (wanted.every((format) => set.variant(format))) {
      this.incoming = null;
      this.current = set;
      this.options.onAdopt(set);
      this.requestShown(set);
      this.note({ kind: 'info', phrase: { key: 'workbench.nowShowing', vars: { name: set.name, width: set.width, height: set.height } } });
    }
  }

  /** The workbench's part of the page, from the current state. */
  render(): void {
    this.renderWanted = this.held;
    if (this.held) return;
    const { scene, passes } = this.options.store.state;
    const maps = this.current;
    // Over a pass that reads a map (not the normal map off, nor a debug channel that reads none).
    this.labels.left.show(passes[0]?.format ? sideLabel(maps, scene.maps.left) : null);
    this.labels.right.show(passes.length > 1 && scene.maps.right ? sideLabel(maps, scene.maps.right) : null);
    renderNumbers(byId('numbers', HTMLTableElement), maps);
    byId('gain', HTMLParagraphElement).textContent = gainSentence(maps);
    renderTilt(byId('tilt', HTMLTableElement), maps);
    drawErrorPicture(byId('error-left', HTMLCanvasElement), byId('error-left-caption', HTMLElement), maps, scene.maps.left);
    drawErrorPicture(byId('error-right', HTMLCanvasElement), byId('error-right-caption', HTMLElement), maps, scene.maps.right);
    const busy = this.incoming ?? maps;
    const basis = this.basis?.progress ?? null;
    this.basisSave.hidden = !this.basis?.saved;
    this.basisShipped.hidden = !maps.shipped;
    this.basisShipped.setAttribute(
      'aria-label',
      t('workbench.basis.shipped.label', { codec: this.basisCodec.value.toUpperCase(), name: maps.name }),
    );
    if (this.basis?.saved) {
      const { codec, map } = this.basis.saved;
      this.basisSave.setAttribute('aria-label', t('workbench.basis.save.label', { codec: codec.toUpperCase(), name: map }));
    }
    this.work.hidden = !busy.progress && !this.opening && !basis;
    if (basis) {
      // basis_universal says nothing while it encodes: the bar is indeterminate, the label names the stage.
      this.progress.removeAttribute('value');
      this.workLabel.textContent = t(`workbench.basis.stage.${basis.stage}`, { codec: basis.codec.toUpperCase() });
    } else if (this.work.hidden) {
      this.workLabel.textContent = ''; // the work ended: what became of it is in the messages below
      this.progress.value = 0;
    } else if (this.opening && !this.incoming) {
      this.progress.removeAttribute('value'); // indeterminate while the Worker decodes the file
      this.workLabel.textContent = t('workbench.reading', { name: this.opening });
    } else if (busy.progress) {
      const { format, quality, fraction } = busy.progress;
      this.progress.value = fraction;
      const vars = { format: formatLabel(format), effort: t(`effort.${quality}`), percent: Math.round(fraction * 100) };
      this.workLabel.textContent = this.incoming
        ? t('workbench.encodingFile', { ...vars, name: this.incoming.name })
        : t('workbench.encoding', vars);
    }
    showMessages(byId('work-messages', HTMLUListElement), this.notes.map(said));
    if (this.profileTable && this.profilesPanel.open) {
      this.profileTable.view.renderProfiles(
        byId('profiles-body', HTMLDivElement),
        this.profileTable.numbers.profileTableOf(maps),
        (formats) => formats.forEach((format) => maps.request(format)),
      );
    }
  }
}
