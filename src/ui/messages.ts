/**
 * What the page says about the GPU's state, as plain data: the renderer's status turned into
 * sentences. The page renders each as text (never as markup: some carry compiler logs).
 */
import type { RendererStatus } from '../scene/renderer';

export interface Message {
  kind: 'info' | 'warning' | 'error';
  text: string;
}

const kib = (bytes: number) => `${(bytes / 1024).toFixed(1)} KiB`;

export function statusMessages(status: Readonly<RendererStatus>): Message[] {
  const messages: Message[] = [];
  if (status.contextLost) {
    messages.push({ kind: 'warning', text: 'The GPU context was lost. Waiting for the browser to give it back; everything will be rebuilt.' });
  }
  const map = status.normalMap;
  if (map?.path === 'compressed') {
    messages.push({ kind: 'info', text: `Normal map: DXT1 (BC1) uploaded compressed with compressedTexImage2D as ${map.internalFormat}, all mip levels, ${kib(map.gpuBytes)} on the GPU.` });
  } else if (map) {
    messages.push({ kind: 'warning', text: `This GPU cannot sample DXT1 (no WEBGL_compressed_texture_s3tc), as on many phones. The map was decoded on the CPU and uploaded as ${map.internalFormat}: the same texels, ${kib(map.gpuBytes)} on the GPU instead of an eighth of that.` });
  } else {
    messages.push({ kind: 'info', text: 'No normal map: the effect is off, so no normal-map texture is on the GPU.' });
  }
  for (const name of status.missingUniforms) {
    const why = name === 'tex_diffuse'
      ? ' The colour still shows only because an unset sampler reads texture unit 0, where the colour texture is bound: swap the units and it breaks without a word.'
      : '';
    messages.push({ kind: 'warning', text: `The program has no uniform "${name}", which the app sets: getUniformLocation returns null (−1 in C) and every uniform call on it does nothing.${why}` });
  }
  if (status.error) {
    const where = status.error.diagnostics[0]?.at;
    const place = where ? ` (${where.file}, line ${where.line})` : '';
    messages.push({ kind: 'error', text: `${status.error.message}${place}. The last good shader keeps drawing.` });
  }
  return messages;
}
