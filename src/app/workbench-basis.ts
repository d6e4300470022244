/**
 * The workbench's Basis Universal encodes, loaded with the first one asked for: the map in
 * hand (its RGBA8 texels, the built-in map's or a brought one's) encoded to UASTC or ETC1S by
 * basis_universal's encoder in its own Worker (src/workbench/basis-client.ts), then the written
 * file read back and measured as a brought Basis file is (src/app/basis-file.ts: transcoded to
 * KTX2Loader's pick on this context, drawn in ASTC's place, level 0 measured against the
 * source), so its figures stand beside the other formats; the file itself can be saved.
 *
 * A built-in map's own Basis files (basisu's) can be measured the same way (bringShipped).
 *
 * Progress is the stages, not a fraction: basis_universal encodes every level in one call
 * that says nothing until it returns, so the bar is indeterminate while it runs. Cancel
 * terminates its Worker; a failure is said in the page's language; the maps on screen stay.
 */
import { num } from '../i18n/i18n';
import { PhrasedError, phraseOf, type Phrase } from '../i18n/phrase';
import { EncodeCancelled } from '../texture/encode-cancelled';
import type { NormalFormat } from '../texture/normal-formats/registry';
import { downloadFile } from '../ui/download';
import { safeFileName } from '../ui/workbench-panel';
import type { BasisCodec } from '../workbench/basis-encode';
import { BasisClient, type BasisStage } from '../workbench/basis-client';
import type { MapSet } from '../workbench/map-set';
import { mipLevelSizes } from '../texture/normals/mip-chains';
import { bringBasisFile } from './basis-file';
import type { LendGPU } from './gpu-file';

/** What the work line shows: the codec and the stage ('loading': the encoder's files on their way; 'shipped': a built-in map's own file and the transcoder on theirs). */
export interface BasisProgress {
  codec: BasisCodec;
  stage: 'loading' | 'shipped' | BasisStage;
}

export interface BasisEncodesOptions {
  lend: LendGPU;
  /** A note for the work messages. */
  note(kind: 'info' | 'error', phrase: Phrase): void;
  /** The measured file is `format`'s variant of `set` now: show it, if `set` is still the map on screen. */
  shown(set: MapSet, format: NormalFormat): void;
  /** The progress or the saved file changed: render the work line again. */
  changed(): void;
}

/** The map's RGBA8 texels (x, y, z; rows top first), made by the map's Worker if not made yet. */
function rgbaOf(set: MapSet): Promise<Uint8Array> {
  const ready = () => set.normalMap('rgba8')?.levels[0].data ?? null;
  const now = ready();
  if (now) return Promise.resolve(now);
  return new Promise((resolve, reject) => {
    const check = () => {
      const rgba = ready();
      const failure = set.failurePhrase('rgba8');
      if (!rgba && !failure) return;
      set.removeEventListener('change', check);
      if (rgba) resolve(rgba);
      else reject(new PhrasedError(failure!));
    };
    set.addEventListener('change', check);
    set.request('rgba8');
    check();
  });
}

export class BasisEncodes {
  private readonly client = new BasisClient(
    () => new Worker(new URL('../workbench/basis-worker.ts', import.meta.url), { type: 'module', name: 'basis' }),
  );
  /** The encode running, if any. */
  progress: BasisProgress | null = null;
  /** The last file written, to save: its bytes and the name it is saved as. */
  saved: { file: Uint8Array; name: string; codec: BasisCodec; map: string } | null = null;
  private run = 0;

  constructor(private readonly options: BasisEncodesOptions) {}

  /** Encodes `set`'s map in `codec`, then reads it back and measures it; any encode running stops first. */
  async encode(set: MapSet, codec: BasisCodec): Promise<void> {
    this.cancelQuietly();
    const run = ++this.run;
    const label = codec.toUpperCase();
    const stage = (next: BasisProgress['stage']) => {
      if (run !== this.run) return;
      this.progress = { codec, stage: next };
      this.options.changed();
    };
    stage('loading');
    try {
      const rgba = await rgbaOf(set);
      if (run !== this.run) return;
      const { file, encodeMs } = await this.client.encode(rgba, set.width, set.height, codec, stage);
      if (run !== this.run) return;
      stage('encoded');
      const brought = await bringBasisFile(file, set.name, set, this.options.lend).catch((error: unknown) => {
        throw new PhrasedError({ key: 'workbench.basis.refused', vars: { codec: label, reason: phraseOf(error) } });
      });
      if (run !== this.run) return;
      const texels = mipLevelSizes(set.width, set.height).reduce((sum, { width, height }) => sum + width * height, 0);
      this.saved = { file, name: `${safeFileName(set.name)}-basis-${codec}.ktx2`, codec, map: set.name };
      this.options.shown(set, brought.format);
      this.options.note('info', {
        key: 'workbench.basis.done',
        vars: {
          codec: label,
          name: set.name,
          kib: { key: 'unit.kib', vars: { value: num(file.byteLength / 1024, 1) } },
          bits: num((8 * file.byteLength) / texels, 2),
          seconds: num(encodeMs / 1000, 1),
          measured: brought.note,
        },
      });
    } catch (error) {
      if (run !== this.run) return;
      if (!(error instanceof EncodeCancelled)) this.options.note('error', phraseOf(error));
    } finally {
      if (run === this.run) {
        this.progress = null;
        this.options.changed();
      }
    }
  }

  /**
   * Reads the built-in map's own Basis file in `codec` (basisu's, made by `npm run assets` with
   * its normal-map options) and measures it as a brought one, beside what the encoder here makes.
   */
  async bringShipped(set: MapSet, codec: BasisCodec): Promise<void> {
    const shipped = set.shipped;
    if (!shipped) return;
    this.cancelQuietly();
    const run = ++this.run;
    this.progress = { codec, stage: 'shipped' };
    this.options.changed();
    try {
      const file = await shipped.basis(codec);
      if (run !== this.run) return;
      const brought = await bringBasisFile(file, `${safeFileName(set.name)}-${codec}.ktx2`, set, this.options.lend);
      if (run !== this.run) return;
      this.options.shown(set, brought.format);
      this.options.note('info', brought.note);
    } catch (error) {
      if (run === this.run) this.options.note('error', phraseOf(error));
    } finally {
      if (run === this.run) {
        this.progress = null;
        this.options.changed();
      }
    }
  }

  /** Stops the encode running (its Worker is terminated); true if one was. */
  cancel(): boolean {
    const running = this.progress;
    if (!running) return false;
    this.cancelQuietly();
    this.progress = null;
    this.options.note('info', { key: 'workbench.basis.cancelled', vars: { codec: running.codec.toUpperCase() } });
    this.options.changed();
    return true;
  }

  /** Stops the encode running, if any, without a word: a later encode or run stands for it. */
  private cancelQuietly(): void {
    this.run++;
    this.client.cancel();
  }

  /** Saves the last file written. */
  save(): void {
    if (this.saved) downloadFile(this.saved.name, this.saved.file as BlobPart, 'image/ktx2');
  }
}
