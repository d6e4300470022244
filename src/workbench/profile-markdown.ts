/**
 * The profile table of the built-in maps as Markdown, for docs/benchmarks/phones.md ("On phones
 * and in glTF"; `npm run phones` writes it; tests/unit/scripts/phone-section.test.ts checks the file holds
 * what the shipped figures give). The numbers are the page's own (src/workbench/profiles.ts).
 */
import type { MapFigures } from '../assets/figures';
import { NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';
import type { DeviceProfile } from '../devices/device-profiles';
import type { BasisTarget } from '../devices/basis-targets';
import { basisFiguresOf } from './basis-figures';
import { profileRows, type ProfileRow } from './profiles';

const DEVICE: Readonly<Record<DeviceProfile, string>> = { desktop: 'Desktop', android: 'Android', iphone: 'iPhone', core: 'WebGL2 core' };
const TARGET: Readonly<Record<BasisTarget, string>> = {
  'astc-4x4': 'ASTC 4×4',
  bc7: 'BC7',
  bc1: 'DXT1 (BC1)',
  bc3: 'DXT5 (BC3)',
  etc1: 'ETC1',
  etc2: 'ETC2 RGBA',
  pvrtc: 'PVRTC',
  rgba32: 'RGBA8',
};

const kib = (bytes: number) => (bytes / 1024).toFixed(1);
const label = (format: NormalFormat) => NORMAL_FORMATS[format].label;

/** The rows of every built-in map, from its shipped figures. */
export function builtInRows(figures: MapFigures): ProfileRow[] {
  return profileRows({
    width: figures.width,
    height: figures.height,
    figuresOf: (format) => figures.variants[format]?.stats ?? null,
    basisFiguresOf: (codec, target) => basisFiguresOf(figures.map, codec, target),
  });
}

/** One table per map: device, format, size, mean and max error, the marks; then KTX2Loader's picks. */
export function profileMarkdown(maps: ReadonlyArray<{ title: string; figures: MapFigures }>): string[] {
  const lines: string[] = [];
  for (const { title, figures } of maps) {
    const rows = builtInRows(figures);
    lines.push(`**${title}** (${figures.width}×${figures.height}, with mips, \`${figures.quality}\` effort):`, '');
    lines.push('| device | format | bits/texel | GPU KiB | mean ° | max ° | |', '|---|---|---:|---:|---:|---:|---|');
    for (const row of rows) {
      for (const entry of row.formats) {
        const marks = [entry.format === row.smallest ? '★' : '', entry.format === row.best ? '◆' : ''].join('');
        const error = entry.figures ? [entry.figures.mean.toFixed(2), entry.figures.max.toFixed(1)] : ['—', '—'];
        lines.push(
          `| ${DEVICE[row.profile]} | ${label(entry.format)} | ${entry.bitsPerTexel} | ${kib(entry.gpuBytes)} | ${error[0]} | ${error[1]} | ${marks} |`,
        );
      }
    }
    lines.push('', '| device | ★ smallest, lowest mean | ◆ lowest mean | KTX2Loader, ETC1S | KTX2Loader, UASTC |', '|---|---|---|---|---|');
    for (const row of rows) {
      const pick = (codec: 'etc1s' | 'uastc') => {
        const { target, agrees, figures } = row.basis[codec];
        return `${TARGET[target]}${agrees ? '' : ' ≠'}${figures ? ` · ${figures.mean.toFixed(2)}°, ${figures.fileBitsPerTexel.toFixed(1)} bits` : ''}`;
      };
      lines.push(
        `| ${DEVICE[row.profile]} | ${row.smallest ? label(row.smallest) : '—'} | ${row.best ? label(row.best) : '—'} | ${pick('etc1s')} | ${pick('uastc')} |`,
      );
    }
    lines.push('');
  }
  return lines;
}
