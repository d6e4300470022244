/**
 * One normal map in every format the workbench compares: the variants made so far (a DDS to
 * draw and to download, its error numbers, its error picture), and the ones on their way.
 * A variant is made only when something asks for it, one at a time, in the encoder Worker.
 */
import type { RGBAImage } from '../scene/renderer';
import { readDDS, type DDSImage } from '../texture/dds';
import type { EncodeQuality, NormalFormat } from '../texture/normal-formats';
import type { VariantResult } from './analyse';
import { EncoderCancelled, type EncoderClient, type WorkerSource } from './encoder-client';
import type { SourceFile } from './protocol';

export interface Variant extends VariantResult {
  image: DDSImage;
}

export interface MapSetOptions {
  /** Shown in labels and download names (plain text). */
  name: string;
  /** The file the variants are made from, fetched only when the first variant is made. */
  file: () => Promise<SourceFile>;
  width: number;
  height: number;
  quality: EncodeQuality;
  /** DDS files to use as they are for some formats (the lesson's own DXT1 maps). */
  given?: Partial<Record<NormalFormat, Uint8Array>>;
}

export class MapSet {
  readonly name: string;
  width: number;
  height: number;
  readonly quality: EncodeQuality;
  private readonly source: WorkerSource;
  private readonly variants = new Map<NormalFormat, Variant>();
  private readonly given: Map<NormalFormat, DDSImage>;
  private readonly givenBytes: Partial<Record<NormalFormat, Uint8Array>>;
  private readonly queue: NormalFormat[] = [];
  private working: NormalFormat | null = null;
  private readonly failures = new Map<NormalFormat, string>();
  /** The format being made and how far along, for the progress bar. */
  progress: { format: NormalFormat; fraction: number } | null = null;
  /** Called when a variant lands, fails or makes progress. */
  onChange: () => void = () => {};

  /** A map from a file someone brought: decoded in the Worker first, to learn its size. */
  static async open(client: EncoderClient, options: Omit<MapSetOptions, 'width' | 'height' | 'file'> & { file: SourceFile }): Promise<MapSet> {
    const file = options.file;
    const set = new MapSet(client, { ...options, width: 0, height: 0, file: async () => file });
    const size = await client.load(set.source);
    set.width = size.width;
    set.height = size.height;
    return set;
  }

  constructor(private readonly client: EncoderClient, options: MapSetOptions) {
    this.name = options.name;
    this.width = options.width;
    this.height = options.height;
    this.quality = options.quality;
    this.source = { key: this, file: options.file };
    this.givenBytes = options.given ?? {};
    this.given = new Map(Object.entries(this.givenBytes).map(([format, bytes]) => [format as NormalFormat, readDDS(bytes)]));
  }

  /** The map to draw in `format`: a given file at once, else the variant once made (null until then). */
  normalMap(format: NormalFormat): DDSImage | null {
    const ready = this.given.get(format) ?? this.variants.get(format)?.image;
    if (!ready || !this.variants.has(format)) this.request(format);
    return ready ?? null;
  }

  errorImage(format: NormalFormat): RGBAImage | null {
    const variant = this.variants.get(format);
    if (!variant) {
      this.request(format);
      return null;
    }
    return { width: this.width, height: this.height, rgba: variant.errorImage };
  }

  variant(format: NormalFormat): Variant | null {
    return this.variants.get(format) ?? null;
  }

  failure(format: NormalFormat): string | null {
    return this.failures.get(format) ?? null;
  }

  /** Every variant made so far, in the order they landed. */
  allVariants(): Variant[] {
    return [...this.variants.values()];
  }

  isPending(format: NormalFormat): boolean {
    return this.working === format || this.queue.includes(format);
  }

  /** Asks for a variant (once); the Worker makes them in turn. */
  request(format: NormalFormat): void {
    if (this.variants.has(format) || this.failures.has(format) || this.isPending(format)) return;
    this.queue.push(format);
    void this.pump();
  }

  /** Drops whatever is queued or being made. */
  cancel(): void {
    this.queue.length = 0;
    this.client.cancel();
  }

  private async pump(): Promise<void> {
    if (this.working) return;
    const format = this.queue.shift();
    if (!format) return;
    this.working = format;
    this.progress = { format, fraction: 0 };
    this.onChange();
    try {
      const result = await this.client.analyse(this.source, format, this.quality, {
        given: this.givenBytes[format],
        onProgress: (fraction) => {
          this.progress = { format, fraction };
          this.onChange();
        },
      });
      this.variants.set(format, { ...result, image: readDDS(result.dds) });
    } catch (error) {
      if (!(error instanceof EncoderCancelled)) this.failures.set(format, error instanceof Error ? error.message : String(error));
    } finally {
      this.working = null;
      this.progress = null;
      this.onChange();
      void this.pump();
    }
  }
}
