/**
 * The workbench's numbers, as DOM: the error table of every format measured, the gain of
 * Z-stripping over plain DXT1, the error by tilt, the flat error pictures and the legend.
 * All text goes in with textContent: map names come from the user's files.
 */
import { num, t } from '../i18n/i18n';
import { say } from '../i18n/phrase';
import { sniffContainer } from '../texture/containers/kinds';
import { ERROR_RAMP_TOP_DEGREES, rampGradientCSS } from '../texture/normals/error-ramp';
import { NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';
import { TILT_BANDS } from '../texture/normals/normal-error';
import type { MapSet, Variant } from '../workbench/map-set';
import { downloadFile } from './download';
import { degrees, formatLabel, kib } from './messages';

function cell(row: HTMLTableRowElement, text: string, header = false): HTMLTableCellElement {
  const element = document.createElement(header ? 'th' : 'td');
  if (header) element.scope = 'row';
  element.textContent = text;
  row.append(element);
  return element;
}

/** A file name made only of safe characters, from whatever the user's file was called. */
export function safeFileName(name: string): string {
  const base = name.split(/[\\/]/).pop() ?? '';
  const stem = base
    .replace(/\.[^.]*$/, '')
    .replace(/[^\w-]+/g, '_')
    .replace(/^_+|_+$/g, '')
    .slice(0, 60);
  return stem || 'normal-map';
}

function download(variant: Variant, set: MapSet): void {
  // Named by what the bytes are: DDS, KTX2 (ETC2, EAC, the lesson's ASTC) or astcenc's .astc (a brought file).
  const container = sniffContainer(variant.dds) ?? 'astc';
  const type = container === 'dds' ? 'image/vnd-ms.dds' : container === 'ktx2' ? 'image/ktx2' : 'application/octet-stream';
  // A transcoded Basis file is a plain KTX2 of its target's blocks: named by its storage, not the side it shows on.
  const what = variant.label ? `basis-${variant.image.format}` : variant.format;
  downloadFile(
    `${safeFileName(set.name)}-${what}-${variant.fromFile ? 'file' : variant.quality}.${container}`,
    variant.dds as BlobPart,
    type,
  );
}

export function gpuBytes(variant: Variant): number {
  return variant.image.levels.reduce((sum, level) => sum + level.data.byteLength, 0);
}

/** A variant's name in the panels: its own label (a transcoded Basis file's), else its format's. */
export const variantLabel = (variant: Variant): string => (variant.label ? say(variant.label) : formatLabel(variant.format));

/** Bits per texel of what the GPU holds: the format's, or for a labelled variant its storage's (level 0). */
function bitsPerTexel(variant: Variant): number {
  if (!variant.label) return NORMAL_FORMATS[variant.format].bitsPerTexel;
  const [level] = variant.image.levels;
  return (level.data.byteLength * 8) / (level.width * level.height);
}

/** A side's label: all of it, and the short form a narrow canvas shows (format and mean) with the rest. */
export interface SideLabelText {
  /** "DXT1 (BC1) · 4 bits/texel · 170.7 KiB · mean 0.72° · max 3.44°" */
  full: string;
  /** ["DXT1 (BC1)", "mean 0.72°"]: the format and the mean (or "measuring…" until its figures are in). */
  short: readonly [format: string, figure: string];
  /** "4 bits/texel · 170.7 KiB · max 3.44°": what the short form leaves out. */
  rest: string;
}

export function sideLabel(set: MapSet, format: NormalFormat): SideLabelText {
  const variant = set.variant(format);
  if (!variant) {
    const name = formatLabel(format);
    const bits = t('workbench.side.bits', { bits: NORMAL_FORMATS[format].bitsPerTexel });
    const state = t(set.failure(format) ? 'workbench.side.failed' : 'workbench.side.measuring');
    return { full: [name, bits, state].join(' · '), short: [name, state], rest: bits };
  }
  const name = variantLabel(variant);
  const bits = t('workbench.side.bits', { bits: bitsPerTexel(variant) });
  const size = kib(gpuBytes(variant));
  const mean = t('workbench.side.mean', { value: degrees(variant.stats.mean) });
  const max = t('workbench.side.max', { value: degrees(variant.stats.max) });
  return { full: [name, bits, size, mean, max].join(' · '), short: [name, mean], rest: [bits, size, max].join(' · ') };
}

/** The effort a variant was made with, in words; a file's ("file") where it was read from one. */
function effortOf(variant: Variant): string {
  return t(variant.fromFile ? 'effort.file' : `effort.${variant.quality}`);
}

/** One row per variant measured, each format's effort levels together: error against time. A variant read from a file is one row. */
export function renderNumbers(table: HTMLTableElement, set: MapSet): void {
  const order = (v: Variant) => NORMAL_FORMAT_NAMES.indexOf(v.format) * 2 + (v.quality === 'fast' ? 0 : 1);
  // A file stands at both efforts: its high copy is left out while its fast one is still the file (a measure re-encodes one effort).
  const twinShown = (variant: Variant) => variant.fromFile && variant.quality === 'high' && set.variant(variant.format, 'fast')?.fromFile;
  const rows = set
    .allVariants()
    .filter((variant) => !twinShown(variant))
    .sort((a, b) => order(a) - order(b))
    .map((variant) => {
      const { format } = variant;
      const row = document.createElement('tr');
      row.dataset.format = format;
      row.dataset.quality = variant.quality;
      cell(row, variantLabel(variant), true);
      cell(row, format === 'rgba8' ? '—' : effortOf(variant));
      cell(row, String(bitsPerTexel(variant)));
      cell(row, kib(gpuBytes(variant)));
      for (const value of [variant.stats.mean, variant.stats.rms, variant.stats.p99, variant.stats.max]) cell(row, degrees(value));
      const texels = variant.image.levels.reduce((sum, level) => sum + level.width * level.height, 0);
      cell(
        row,
        variant.encodeMs === null
          ? '—'
          : t('workbench.encodeTime', { ms: variant.encodeMs.toFixed(0), rate: num(texels / variant.encodeMs / 1000, 2) }),
      );
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = t('workbench.download');
      const kind = sniffContainer(variant.dds);
      const container = kind === 'dds' ? 'DDS' : kind === 'ktx2' ? 'KTX2' : '.astc';
      button.setAttribute(
        'aria-label',
        t('workbench.download.label', { format: variantLabel(variant), effort: effortOf(variant), container }),
      );
      button.addEventListener('click', () => download(variant, set));
      cell(row, '').append(button);
      return row;
    });
  table.tBodies[0].replaceChildren(...rows);
}

/** How much Z-stripping changes DXT1's mean error, in words; empty until both are measured. */
export function gainSentence(set: MapSet): string {
  const plain = set.variant('bc1');
  const stripped = set.variant('bc1-xy');
  if (!plain || !stripped) return '';
  const change = (stripped.stats.mean - plain.stats.mean) / plain.stats.mean;
  return t(change < 0 ? 'workbench.gain.lower' : 'workbench.gain.raise', {
    percent: num(Math.abs(change * 100), 1),
    from: degrees(plain.stats.mean),
    to: degrees(stripped.stats.mean),
    maxFrom: degrees(plain.stats.max),
    maxTo: degrees(stripped.stats.max),
  });
}

export function renderTilt(table: HTMLTableElement, set: MapSet): void {
  const variants = NORMAL_FORMAT_NAMES.map((format) => set.variant(format)).filter((v): v is Variant => v !== null);
  table.caption!.textContent = t('workbench.tilt.effort', { effort: t(`effort.${set.quality}`) });
  const head = document.createElement('tr');
  cell(head, t('workbench.col.format'), true).scope = 'col';
  for (const [from, to] of TILT_BANDS) cell(head, t('workbench.tilt.band', { from, to: Math.min(90, Math.round(to)) }), true).scope = 'col';
  table.tHead!.replaceChildren(head);
  const counts = variants[0]?.byTilt.map((band) => band.texels) ?? [];
  const rows = variants.map((variant) => {
    const row = document.createElement('tr');
    cell(row, variantLabel(variant), true);
    for (const band of variant.byTilt) cell(row, band.texels ? degrees(band.mean) : '—');
    return row;
  });
  if (variants.length) {
    const row = document.createElement('tr');
    cell(row, t('workbench.tilt.texels'), true);
    for (const count of counts) cell(row, String(count));
    rows.push(row);
  }
  table.tBodies[0].replaceChildren(...rows);
}

/** Draws a variant's error picture into a 2D canvas, one canvas pixel per texel. */
export function drawErrorPicture(canvas: HTMLCanvasElement, caption: HTMLElement, set: MapSet, format: NormalFormat | null): void {
  const variant = format ? set.variant(format) : null;
  const figure = canvas.closest('figure');
  if (figure) figure.hidden = format === null;
  const context = canvas.getContext('2d');
  if (!variant || !context || variant.errorImage.length !== set.width * set.height * 4) {
    caption.textContent = format ? t('workbench.caption.measuring', { format: formatLabel(format) }) : '';
    context?.clearRect(0, 0, canvas.width, canvas.height);
    return;
  }
  canvas.width = set.width;
  canvas.height = set.height;
  context.putImageData(
    new ImageData(
      new Uint8ClampedArray(variant.errorImage.buffer as ArrayBuffer, variant.errorImage.byteOffset, variant.errorImage.byteLength),
      set.width,
      set.height,
    ),
    0,
    0,
  );
  caption.textContent = t('workbench.caption', {
    format: variantLabel(variant),
    mean: degrees(variant.stats.mean),
    max: degrees(variant.stats.max),
  });
}

export function renderLegend(bar: HTMLElement, ticks: HTMLElement): void {
  bar.style.background = rampGradientCSS();
  const halves = Array.from({ length: 2 * ERROR_RAMP_TOP_DEGREES + 1 }, (_, i) => i / 2);
  const steps = halves.map((d) => {
    const value = Number.isInteger(d) ? String(d) : num(d, 1);
    return d === ERROR_RAMP_TOP_DEGREES ? t('workbench.legend.top', { value }) : t('unit.degrees', { value });
  });
  ticks.replaceChildren(...steps.map((text) => Object.assign(document.createElement('span'), { textContent: text })));
}
