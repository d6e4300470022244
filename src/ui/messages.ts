/**
 * What the page says about the GPU's state, as plain data: the renderer's status turned into
 * sentences in the page's language (src/i18n). The page renders each as text (never as markup:
 * some carry compiler logs). A message the page keeps is a `Note`: its phrase, said again in the
 * language of the moment each time it is shown.
 */
import { num, t } from '../i18n/i18n';
import { say, type Phrase } from '../i18n/phrase';
import type { RendererStatus } from '../scene/renderer';
import { extensionOf, samples } from '../devices/device-profiles';
import { NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';

export interface Message {
  kind: 'info' | 'warning' | 'error';
  text: string;
}

/** A message kept by a panel (a note): its words are made when it is shown. */
export interface Note {
  kind: Message['kind'];
  phrase: Phrase;
}

export const said = (note: Note): Message => ({ kind: note.kind, text: say(note.phrase) });

/** A format's name as the panels show it ("DXT1 sin Z" / "Z-stripped DXT1"). */
export const formatLabel = (format: NormalFormat) => t(`format.${format}`);

export const kib = (bytes: number) => t('unit.kib', { value: num(bytes / 1024, 1) });

/** An angle for people: two decimals, the language's decimal mark; a dash when there is none. */
export const degrees = (x: number, digits = 2) => (Number.isFinite(x) ? t('unit.degrees', { value: num(x, digits) }) : '—');

/** "Left: …" / "Right: …" before what a side of the split shows; nothing when the view is not split. */
export function onSide(text: string, side: number, sides: number): string {
  if (sides < 2) return text;
  return t(side === 0 ? 'page.side.left' : 'page.side.right', { what: text });
}

/** The course's `tex_image` slip and its kin: a uniform the app sets that the shader does not declare. */
export function missingUniformMessage(name: string): Message {
  const text = t('status.missingUniform', { name });
  return { kind: 'warning', text: name === 'tex_diffuse' ? `${text} ${t('status.missingUniform.diffuse')}` : text };
}

const capitalised = (text: string) => text.charAt(0).toUpperCase() + text.slice(1);

/**
 * The renderer's status in sentences. `names`: what each side shows, where that is not its
 * format's name (a transcoded Basis file in ASTC's place: "Basis UASTC → BC7 …").
 */
export function statusMessages(
  status: Readonly<RendererStatus>,
  formats: ReadonlyArray<NormalFormat | null>,
  names: ReadonlyArray<string | undefined> = [],
): Message[] {
  const messages: Message[] = [];
  if (status.contextLost) messages.push({ kind: 'warning', text: t('status.contextLost') });
  const sides = status.normalMaps.length;
  status.normalMaps.forEach((map, i) => {
    const format = formats[i];
    if (!map || !format) return;
    const vars = { format: names[i] ?? formatLabel(format), internal: map.internalFormat, size: kib(map.gpuBytes) };
    const { device } = status;
    const texture = NORMAL_FORMATS[format].texture;
    // Standing in for a device: its name, and, where it lacks the format, the extension it lacks.
    if (device && (map.path === 'compressed' || !samples(device, texture))) {
      const key = map.path === 'compressed' ? 'profiles.status.compressed' : 'profiles.status.noExtension';
      messages.push({
        kind: 'info',
        text: onSide(t(key, { ...vars, device: t(`profiles.device.${device}`), extension: extensionOf(texture) ?? '' }), i, sides),
      });
    } else if (map.path === 'compressed' && map.rowsTopDown) {
      messages.push({ kind: 'info', text: onSide(t('status.rowsTopDown', vars), i, sides) });
    } else if (map.path === 'compressed') {
      messages.push({ kind: 'info', text: onSide(t('status.compressed', vars), i, sides) });
    } else if (map.path === 'unavailable') {
      const text = t('status.unavailable', { ...vars, extension: map.missingExtension ?? '' });
      messages.push({ kind: 'warning', text: onSide(text, i, sides) });
    } else if (map.internalFormat === 'RGBA8' && format === 'rgba8') {
      messages.push({ kind: 'info', text: onSide(t('status.rgba8', vars), i, sides) });
    } else if (map.decodedBecause === 'not-flippable') {
      messages.push({ kind: 'info', text: onSide(t('status.notFlippable', vars), i, sides) });
    } else {
      // "this GPU cannot…": lower case after "Left: ", a capital when it opens the sentence.
      const text = t('status.noExtension', vars);
      messages.push({ kind: 'warning', text: sides > 1 ? onSide(text, i, sides) : capitalised(text) });
    }
  });
  if (status.normalMaps.every((map) => !map)) messages.push({ kind: 'info', text: t('status.noNormalMap') });
  for (const name of status.missingUniforms) messages.push(missingUniformMessage(name));
  if (status.error) {
    const where = status.error.diagnostics[0]?.at;
    const place = where ? t('status.compileError.place', { file: where.file, line: where.line }) : '';
    const stays = t(status.fallback ? 'status.compileError.fallback' : 'status.compileError.lastGood');
    messages.push({ kind: 'error', text: `${t('status.compileError', { message: status.error.message, place })} ${stays}` });
  }
  return messages;
}
