/**
 * One normal map in every format and effort the workbench compares: the variants made so far
 * (a DDS to draw and to download, its error numbers, its error picture, its encode time), and
 * the ones on their way. A variant is made only when something asks for it, one at a time, in
 * the encoder Worker.
 *
 * `given` files (the lesson's own DXT1 maps) are drawn at once, before anything is measured;
 * the measurement still encodes, so the page can show what the encode costs.
 */
import type { RGBAImage } from '../texture/rgba-image';
import { readDDS, type DDSImage } from '../texture/dds';
import type { EncodeQuality, NormalFormat } from '../texture/normal-formats';
import type { VariantResult } from './analyse';
import { EncodeCancelled, type EncoderClient, type WorkerSource } from './encoder-client';
import type { SourceFile } from './protocol';

export interface Variant extends VariantResult {
  image: DDSImage;
  quality: EncodeQuality;
}

export interface MapSetOptions {
  /** Shown in labels and download names (plain text). */
  name: string;
  width: number;
  height: number;
  /** The effort of the variants made for display. */
  quality: EncodeQuality;
  /** The file the variants are made from, fetched only when the first variant is made. */
  file: () => Promise<SourceFile>;
  /** DDS files to draw before any variant is made (the lesson's own DXT1 maps). */
  given?: Partial<Record<NormalFormat, Uint8Array>>;
}

const keyOf = (format: NormalFormat, quality: EncodeQuality) => `${format}:${quality}`;

/** Dispatches 'change' when a variant lands, fails or makes progress, or the effort changes. */
export class MapSet extends EventTarget {
  readonly name: string;
  width: number;
  height: number;
  private effort: EncodeQuality;
  private readonly source: WorkerSource;
  private readonly variants = new Map<string, Variant>();
  private readonly given: Map<NormalFormat, DDSImage>;
  private readonly queue: Array<{ format: NormalFormat; quality: EncodeQuality }> = [];
  private working: string | null = null;
  /** Set by this set's own cancel(); a cancel meant for another set re-queues the job instead. */
  private cancelled = false;
  private readonly failures = new Map<string, string>();
  /** The variant being made and how far along, for the progress bar. */
  progress: { format: NormalFormat; quality: EncodeQuality; fraction: number } | null = null;

  /** A map from a file someone brought: decoded in the Worker first, to learn its size. */
  static async open(client: EncoderClient, options: Omit<MapSetOptions, 'width' | 'height' | 'file'> & { file: SourceFile }): Promise<MapSet> {
    const file = options.file;
    const set = new MapSet(client, { ...options, width: 0, height: 0, file: () => Promise.resolve(file) });
    const size = await client.load(set.source);
    set.width = size.width;
    set.height = size.height;
    return set;
  }

  constructor(private readonly client: EncoderClient, options: MapSetOptions) {
    super();
    this.name = options.name;
    this.width = options.width;
    this.height = options.height;
    this.effort = options.quality;
    this.source = { key: this, file: options.file };
    this.given = new Map(Object.entries(options.given ?? {}).map(([format, bytes]) => [format as NormalFormat, readDDS(bytes)]));
  }

  private changed(): void {
    this.dispatchEvent(new Event('change'));
  }

  get quality(): EncodeQuality {
    return this.effort;
  }

  /** Changes the effort of what is drawn; the variants of the other effort stay measured. */
  setQuality(quality: EncodeQuality): void {
    this.effort = quality;
    this.changed();
  }

  /**
   * The map to draw in `format`: the variant of the current effort once made; meanwhile one of
   * another effort or a given file, so the screen never goes empty; null until one exists.
   * A pure read: whoever shows a format asks for it with `request`.
   */
  normalMap(format: NormalFormat): DDSImage | null {
    return this.variant(format)?.image ?? this.variant(format, this.otherEffort())?.image ?? this.given.get(format) ?? null;
  }

  /** The per-texel error picture of `format` (the current effort's, else the other's), or null. A pure read. */
  errorImage(format: NormalFormat): RGBAImage | null {
    const variant = this.variant(format) ?? this.variant(format, this.otherEffort());
    return variant ? { width: this.width, height: this.height, rgba: variant.errorImage } : null;
  }

  private otherEffort(): EncodeQuality {
    return this.effort === 'high' ? 'fast' : 'high';
  }

  variant(format: NormalFormat, quality: EncodeQuality = this.effort): Variant | null {
    return this.variants.get(keyOf(format, quality)) ?? null;
  }

  failure(format: NormalFormat, quality: EncodeQuality = this.effort): string | null {
    return this.failures.get(keyOf(format, quality)) ?? null;
  }

  /** Every variant made so far. */
  allVariants(): Variant[] {
    return [...this.variants.values()];
  }

  /** True while the Worker is making a variant or has some queued (the measurements wait for quiet). */
  get busy(): boolean {
    return this.working !== null || this.queue.length > 0;
  }

  isPending(format: NormalFormat, quality: EncodeQuality = this.effort): boolean {
    const key = keyOf(format, quality);
    return this.working === key || this.queue.some((job) => keyOf(job.format, job.quality) === key);
  }

  /** Asks for a variant (once); the Worker makes them in turn. */
  request(format: NormalFormat, quality: EncodeQuality = this.effort): void {
    const key = keyOf(format, quality);
    if (this.variants.has(key) || this.failures.has(key) || this.isPending(format, quality)) return;
    this.queue.push({ format, quality });
    void this.pump();
  }

  /** Drops whatever this set has queued or is making. */
  cancel(): void {
    this.queue.length = 0;
    this.cancelled = true;
    this.client.cancel();
  }

  private async pump(): Promise<void> {
    if (this.working) return;
    const job = this.queue.shift();
    if (!job) return;
    const { format, quality } = job;
    const key = keyOf(format, quality);
    this.working = key;
    this.progress = { format, quality, fraction: 0 };
    this.changed();
    try {
      const result = await this.client.analyse(this.source, format, quality, {
        onProgress: (fraction) => {
          this.progress = { format, quality, fraction };
          this.changed();
        },
      });
      this.variants.set(key, { ...result, quality, image: readDDS(result.dds) });
    } catch (error) {
      if (!(error instanceof EncodeCancelled)) this.failures.set(key, error instanceof Error ? error.message : String(error));
      else if (!this.cancelled) this.queue.unshift(job); // the Worker was stopped for another map: try again
    } finally {
      this.cancelled = false;
      this.working = null;
      this.progress = null;
      this.changed();
      void this.pump();
    }
  }
}
