/**
 * The lesson's normal-map formats, one descriptor each (the modules beside this one, shaped by
 * descriptor.ts), in the order the page lists them. Adding a format is one module and one line
 * here (and its label in src/i18n/strings/formats.ts); tests/unit/texture/normal-formats/registry.test.ts
 * walks this list and round-trips every format. Data only: the page's first load plans with it
 * and carries no codec (those are src/texture/normal-codec.ts).
 */
import type { NormalFormatDescriptor } from './descriptor';
import { astc } from './astc';
import { bc1 } from './bc1';
import { bc1XY } from './bc1-xy';
import { bc3n } from './bc3n';
import { bc5 } from './bc5';
import { bc7 } from './bc7';
import { eacRG } from './eac-rg';
import { etc2 } from './etc2';
import { etc2XY } from './etc2-xy';
import { rgba8 } from './rgba8';

export type { EncodeQuality, LayoutDefine, NormalEncoder, NormalFormatDescriptor, NormalLayout } from './descriptor';

const REGISTRY = [rgba8, bc1, bc1XY, bc3n, bc5, etc2, etc2XY, eacRG, astc, bc7] as const;

/** A normal-map format's one name. */
export type NormalFormat = (typeof REGISTRY)[number]['id'];

export const NORMAL_FORMATS: { readonly [F in NormalFormat]: NormalFormatDescriptor<F> } = Object.fromEntries(
  REGISTRY.map((format) => [format.id, format]),
) as {
  readonly [F in NormalFormat]: NormalFormatDescriptor<F>;
};

export const NORMAL_FORMAT_NAMES: NormalFormat[] = REGISTRY.map((format) => format.id);

/** Formats the page reads from other tools' files but does not make itself (ASTC: ARM's astcenc). */
export const MADE_ELSEWHERE: ReadonlySet<NormalFormat> = new Set(
  REGISTRY.filter((format) => format.encoder === null).map((format) => format.id),
);

/** Whether a text (a link's `left=`, the CLI's `--format`, a Worker's message) names a format. */
export function isNormalFormat(value: unknown): value is NormalFormat {
  return (NORMAL_FORMAT_NAMES as readonly unknown[]).includes(value);
}
