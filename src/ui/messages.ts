/**
 * What the page says about the GPU's state, as plain data: the renderer's status turned into
 * sentences. The page renders each as text (never as markup: some carry compiler logs).
 */
import type { RendererStatus } from '../scene/renderer';
import { NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats';

export interface Message {
  kind: 'info' | 'warning' | 'error';
  text: string;
}

export const kib = (bytes: number) => `${(bytes / 1024).toFixed(1)} KiB`;

/** The course's `tex_image` slip and its kin: a uniform the app sets that the shader does not declare. */
export function missingUniformMessage(name: string): Message {
  const why = name === 'tex_diffuse'
    ? ' The colour still shows only because an unset sampler reads texture unit 0, where the colour texture is bound: swap the units and it breaks without a word.'
    : '';
  return { kind: 'warning', text: `The program has no uniform "${name}": the shader does not declare "${name}", which the app sets, so getUniformLocation returns null (−1 in C) and every uniform call on it does nothing.${why}` };
}

export function statusMessages(status: Readonly<RendererStatus>, formats: ReadonlyArray<NormalFormat | null>): Message[] {
  const messages: Message[] = [];
  if (status.contextLost) {
    messages.push({ kind: 'warning', text: 'The GPU context was lost, so nothing is drawn until the browser gives it back; then everything is rebuilt. Your text in the editor is kept.' });
  }
  const sides = status.normalMaps.length > 1 ? ['Left', 'Right'] : [''];
  status.normalMaps.forEach((map, i) => {
    const format = formats[i];
    const side = sides[i] ? `${sides[i]}: ` : '';
    if (!map || !format) return;
    const label = NORMAL_FORMATS[format].label;
    if (map.path === 'compressed') {
      messages.push({ kind: 'info', text: `${side}${label} uploaded compressed with compressedTexImage2D as ${map.internalFormat}, all mip levels, ${kib(map.gpuBytes)} on the GPU.` });
    } else if (map.internalFormat === 'RGBA8' && format === 'rgba8') {
      messages.push({ kind: 'info', text: `${side}${label} uploaded as RGBA8, ${kib(map.gpuBytes)} on the GPU.` });
    } else if (map.decodedBecause === 'not-flippable') {
      messages.push({ kind: 'info', text: `${side}${label} was decoded on the CPU and uploaded as ${map.internalFormat} (${kib(map.gpuBytes)} on the GPU): the lab turns every texture upside down for GL, and these blocks cannot be turned without decoding them. The texels are the format's own.` });
    } else {
      messages.push({ kind: 'warning', text: `${side}this GPU cannot sample ${label} (its compressed-texture extension is missing, as on many phones). The map was decoded on the CPU and uploaded as ${map.internalFormat}: the same texels, ${kib(map.gpuBytes)} on the GPU.` });
    }
  });
  if (status.normalMaps.every((map) => !map)) {
    messages.push({ kind: 'info', text: 'No normal map is read: no normal-map texture is on the GPU.' });
  }
  for (const name of status.missingUniforms) messages.push(missingUniformMessage(name));
  if (status.error) {
    const where = status.error.diagnostics[0]?.at;
    const place = where ? ` (${where.file}, line ${where.line})` : '';
    const stays = status.fallback
      ? ' Nothing of your text has built yet, so the step’s own shader is drawn in its place; your text stays in the editor.'
      : ' The last good image stays.';
    messages.push({ kind: 'error', text: `${status.error.message}${place}.${stays}` });
  }
  return messages;
}
