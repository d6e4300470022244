/** Where the renderer gets its CPU-side textures and meshes; it keeps them, to rebuild after a context loss. */
import type { DDSImage } from '../texture/containers/dds';
import type { LengthImage } from '../texture/normals/length-map';
import type { NormalFormat } from '../texture/normal-formats/registry';
import type { RGBAImage } from '../texture/rgba-image';
import type { DrawItem, MeshName } from '../mesh/scene-meshes';

export type ColourImage = TexImageSource & { width: number; height: number };

export interface TextureSource {
  /**
   * The colour texture, already flipped for GL (v = 0 at the bottom); null while it is on its way
   * (a pass that reads it waits, as for a normal map).
   */
  colour: ColourImage | null;
  /** A normal map, or null while it is on its way (whoever brings it then asks for a frame). A pure read. */
  normalMap(format: NormalFormat): DDSImage | null;
  /** The per-texel error of a normal map as a colour ramp, or null while it is on its way. A pure read. */
  errorImage(format: NormalFormat): RGBAImage | null;
  /** What a mesh name draws, or null while it is being built (three.js loads on demand). */
  items(mesh: MeshName): readonly DrawItem[] | null;
  /**
   * Toksvig's kept-length texture of `map`, the RGBA8 map (src/texture/normals/length-map.ts),
   * made elsewhere (the page: in a Worker): null while it is being made (whoever makes it then
   * asks for a frame). Absent: the renderer makes it itself, on its own thread.
   */
  normalLength?(map: DDSImage): LengthImage | null;
}
