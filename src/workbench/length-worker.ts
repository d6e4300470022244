/**
 * Toksvig's kept-length texture (src/texture/normals/length-map.ts) made in a Worker of its own:
 * for a 4096² map it is about three seconds of work (decoding every texel and averaging the whole
 * chain), which on the page's thread would freeze it while the highlight view opens. The page
 * sends level 0 of the RGBA8 map and gets the texture back (src/app/kept-lengths.ts).
 */
/// <reference lib="webworker" />
import type { DDSImage } from '../texture/containers/dds';
import { normalLengthMap, type LengthImage } from '../texture/normals/length-map';

declare const self: DedicatedWorkerGlobalScope;

/** What the page sends: the RGBA8 map, level 0's texels only (the other levels' sizes, empty). */
export interface LengthRequest {
  id: number;
  map: DDSImage;
}

export type LengthReply = { id: number; image: LengthImage } | { id: number; message: string };

self.onmessage = (event: MessageEvent<LengthRequest>) => {
  const { id, map } = event.data;
  try {
    const image = normalLengthMap(map);
    self.postMessage(
      { id, image } satisfies LengthReply,
      image.levels.map((level) => level.data.buffer as ArrayBuffer),
    );
  } catch (error) {
    self.postMessage({ id, message: error instanceof Error ? error.message : String(error) } satisfies LengthReply);
  }
};
