/**
 * One normal map in every format and effort the workbench compares: the variants made so far
 * (a DDS to draw and to download, its error numbers, its error picture, its encode time), and
 * the ones on their way. A variant is made only when something asks for it, one at a time, in
 * the encoder Worker.
 *
 * `given` files are drawn at once, before anything is measured. A built-in map's `shipped`
 * variants (made and measured by `npm run assets`) are fetched when asked for instead of being
 * encoded: no Worker works for them unless someone asks to measure the encoder itself
 * (`measure`) or wants the other effort.
 */
import type { Finding } from '../doctor/finding';
import type { MapFigures } from '../assets/figures';
import { phraseOf, say, type Phrase } from '../i18n/phrase';
import type { DDSImage } from '../texture/containers/dds';
import type { RGBAImage } from '../texture/rgba-image';
import { sniffContainer } from '../texture/containers/kinds';
import { readDDS } from '../texture/containers/dds';
import type { EncodeQuality, NormalFormat } from '../texture/normal-formats/registry';
import type { VariantResult } from './analyse';
import { EncodeCancelled } from '../texture/encode-cancelled';
import type { EncoderClient, WorkerSource } from './encoder-client';
import type { GreenReading, SourceFile } from './protocol';
import type { BasisCodec } from './basis-encode';

export interface Variant extends VariantResult {
  image: DDSImage;
  quality: EncodeQuality;
  /** What it is, where that is not its format: a Basis file transcoded for this device ("Basis UASTC → BC7"). */
  label?: Phrase;
  /** Read from a file (brought, or written by the Basis encoder): the same variant at either effort, shown once. */
  fromFile?: true;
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
  /** Texture files (DDS or KTX2) to draw before any variant is made. */
  given?: Partial<Record<NormalFormat, Uint8Array>>; // DDS files
  /** A built-in map's variants as `npm run assets` made them: fetched on request, not encoded. */
  shipped?: ShippedVariants;
}

/** Where a built-in map's shipped variants come from (src/assets/manifest.ts names the files). */
export interface ShippedVariants {
  figures: MapFigures;
  /** The texture file of a format at the figures' effort, or null where none is shipped (then it is encoded). */
  texture(format: NormalFormat): Promise<Uint8Array> | null;
  /** The error picture of a format, RGBA rows top first. */
  errorImage(format: NormalFormat): Promise<Uint8Array>;
  /** The map's Basis Universal file in a codec, as basisu made it (`npm run assets`): fetched when asked for. */
  basis(codec: BasisCodec): Promise<Uint8Array>;
}

const keyOf = (format: NormalFormat, quality: EncodeQuality) => `${format}:${quality}`;

/** The detail of a MapSet's 'change': what a frame would draw differently now ('normal-map' also covers its error picture), or null. */
export interface MapSetChange {
  drawn: 'normal-map' | 'error-image' | null;
}

/**
 * A texture file's image: a DDS file read at once; KTX2 (the ETC2 and EAC variants) with its
 * reader and ktx-parse, loaded the first time one is needed, not with the page.
 */
async function readTexture(bytes: Uint8Array): Promise<DDSImage> {
  if (sniffContainer(bytes) === 'dds') return readDDS(bytes);
  return (await import('../texture/containers/texture-file')).readTextureFile(bytes);
}

/** Dispatches 'change' (detail: MapSetChange) when a variant lands, fails or makes progress, or the effort changes. */
export class MapSet extends EventTarget {
  readonly name: string;
  width: number;
  height: number;
  private effort: EncodeQuality;
  private readonly source: WorkerSource;
  private readonly variants = new Map<string, Variant>();
  private readonly given: Map<NormalFormat, DDSImage>;
  private readonly queue: Array<{ format: NormalFormat; quality: EncodeQuality }> = [];
  /** A built-in map's variants as shipped (their figures read by the profile table too); null for a brought map. */
  readonly shipped: ShippedVariants | null;
  /** Shipped variants being fetched, by key. */
  private readonly fetching = new Set<string>();
  private working: string | null = null;
  /** Set by this set's own cancel(); a cancel meant for another set re-queues the job instead. */
  private cancelled = false;
  /** Why a variant could not be made, as a phrase (said in the page's language when shown). */
  private readonly failures = new Map<string, Phrase>();
  /** A brought map's green convention as guessed when it was read (null: a built-in map, or not read yet). */
  green: GreenReading | null = null;
  /** What the doctor found in a brought map when it was read (null: a built-in map, or not read yet). */
  findings: Finding[] | null = null;
  /** The variant being made and how far along, for the progress bar. */
  progress: { format: NormalFormat; quality: EncodeQuality; fraction: number } | null = null;

  /** A map from a file someone brought: decoded in the Worker first, to learn its size. */
  static async open(
    client: EncoderClient,
    options: Omit<MapSetOptions, 'width' | 'height' | 'file'> & { file: SourceFile },
  ): Promise<MapSet> {
    const file = options.file;
    const set = new MapSet(client, { ...options, width: 0, height: 0, file: () => Promise.resolve(file) });
    const size = await client.load(set.source);
    set.width = size.width;
    set.height = size.height;
    set.green = size.green;
    set.findings = size.findings;
    return set;
  }

  constructor(
    private readonly client: EncoderClient,
    options: MapSetOptions,
  ) {
    super();
    this.name = options.name;
    this.width = options.width;
    this.height = options.height;
    this.effort = options.quality;
    this.source = { key: this, file: options.file };
    this.given = new Map(Object.entries(options.given ?? {}).map(([format, bytes]) => [format as NormalFormat, readDDS(bytes)]));
    this.shipped = options.shipped ?? null;
  }

  /** Tells the listeners; `drawn` says what a frame would now draw differently, if anything. */
  private changed(drawn: MapSetChange['drawn'] = null): void {
    this.dispatchEvent(new CustomEvent<MapSetChange>('change', { detail: { drawn } }));
  }

  get quality(): EncodeQuality {
    return this.effort;
  }

  /** Changes the effort of what is drawn; the variants of the other effort stay measured. */
  setQuality(quality: EncodeQuality): void {
    this.effort = quality;
    this.changed('normal-map');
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
    const ready = (v: Variant | null) => (v && v.errorImage.length === this.width * this.height * 4 ? v : null);
    const variant = ready(this.variant(format)) ?? ready(this.variant(format, this.otherEffort()));
    return variant ? { width: this.width, height: this.height, rgba: variant.errorImage } : null;
  }

  private otherEffort(): EncodeQuality {
    return this.effort === 'high' ? 'fast' : 'high';
  }

  variant(format: NormalFormat, quality: EncodeQuality = this.effort): Variant | null {
    return this.variants.get(keyOf(format, quality)) ?? null;
  }

  /** Why the variant could not be made, in the page's language; null when it did not fail. */
  failure(format: NormalFormat, quality: EncodeQuality = this.effort): string | null {
    const phrase = this.failurePhrase(format, quality);
    return phrase ? say(phrase) : null;
  }

  failurePhrase(format: NormalFormat, quality: EncodeQuality = this.effort): Phrase | null {
    return this.failures.get(keyOf(format, quality)) ?? null;
  }

  /** Every variant made so far. */
  allVariants(): Variant[] {
    return [...this.variants.values()];
  }

  /** True while the Worker is making a variant or has some queued, or a shipped one is on its way (the measurements wait for quiet). */
  get busy(): boolean {
    return this.working !== null || this.queue.length > 0 || this.fetching.size > 0;
  }

  isPending(format: NormalFormat, quality: EncodeQuality = this.effort): boolean {
    const key = keyOf(format, quality);
    return this.working === key || this.fetching.has(key) || this.queue.some((job) => keyOf(job.format, job.quality) === key);
  }

  /** Asks for a variant (once): a shipped one is fetched, any other is made by the Worker, in turn. */
  request(format: NormalFormat, quality: EncodeQuality = this.effort): void {
    const key = keyOf(format, quality);
    if (this.variants.has(key) || this.failures.has(key) || this.isPending(format, quality)) return;
    const shipped = this.shipped && this.shipped.figures.quality === quality ? this.shipped.figures.variants[format] : undefined;
    const texture = shipped ? this.shipped!.texture(format) : null;
    if (shipped && texture) {
      // The texture first (the frame waits for it), then its error picture.
      this.fetching.add(key);
      const failed = (error: unknown) => this.failures.set(key, phraseOf(error));
      void texture
        .then(async (bytes) => {
          const variant: Variant = {
            format,
            dds: bytes,
            stats: shipped.stats,
            byTilt: shipped.byTilt,
            errorImage: new Uint8Array(0),
            encodeMs: null,
            quality,
            image: await readTexture(bytes),
          };
          this.variants.set(key, variant);
          this.changed('normal-map');
          return this.shipped!.errorImage(format).then((errorImage) => {
            if (this.variants.get(key) === variant) this.variants.set(key, { ...variant, errorImage });
          });
        })
        .then(
          () => 'error-image' as const,
          (error: unknown) => (failed(error), null),
        )
        .then((drawn) => {
          this.fetching.delete(key);
          this.changed(drawn);
        });
      return;
    }
    this.queue.push({ format, quality });
    void this.pump();
  }

  /**
   * A file someone brought as this map's `format` (an ASTC or BC7 file made from this very map by
   * another tool), measured against the map's source in the Worker on `decoded`, its level 0 as
   * the GPU decoded it (RGBA8, rows top first). It stands for that format at every effort, in
   * place of what was shipped or encoded, until another map is chosen. `label`: what the panels
   * call it, where that is not the format (a Basis file, transcoded, shown on its layout's side).
   */
  async addFile(format: NormalFormat, bytes: Uint8Array, image: DDSImage, decoded: Uint8Array, label?: Phrase): Promise<void> {
    const result = await this.client.analyse(this.source, format, this.effort, { given: bytes, decoded });
    for (const quality of ['fast', 'high'] as const) {
      const key = keyOf(format, quality);
      this.failures.delete(key);
      this.variants.set(key, { ...result, quality, image, fromFile: true, ...(label && { label }) });
    }
    this.changed('normal-map');
  }

  /** Encodes a variant in the Worker even if it was shipped, to measure what the encoder costs here. */
  measure(format: NormalFormat, quality: EncodeQuality = this.effort): void {
    const key = keyOf(format, quality);
    if (this.isPending(format, quality) || this.variants.get(key)?.encodeMs != null) return;
    this.failures.delete(key);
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
    let landed = false;
    this.changed();
    try {
      const result = await this.client.analyse(this.source, format, quality, {
        onProgress: (fraction) => {
          this.progress = { format, quality, fraction };
          this.changed();
        },
      });
      this.variants.set(key, { ...result, quality, image: await readTexture(result.dds) });
      landed = true;
    } catch (error) {
      if (!(error instanceof EncodeCancelled)) this.failures.set(key, phraseOf(error));
      else if (!this.cancelled) this.queue.unshift(job); // the Worker was stopped for another map: try again
    } finally {
      this.cancelled = false;
      this.working = null;
      this.progress = null;
      this.changed(landed ? 'normal-map' : null);
      void this.pump();
    }
  }
}
