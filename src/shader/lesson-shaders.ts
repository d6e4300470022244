/** The lesson's GLSL files, imported as text (Vite's `?raw`), and their chunks by include name. */
import cubeFragment from '../../shaders/cube.frag?raw';
import cubeVertex from '../../shaders/cube.vert?raw';
import normalUnpack from '../../shaders/chunks/normal_unpack.glsl?raw';
import safeMath from '../../shaders/chunks/safe_math.glsl?raw';
import srgb from '../../shaders/chunks/srgb.glsl?raw';
import overlayFragment from '../../shaders/overlay.frag?raw';
import overlayVertex from '../../shaders/overlay.vert?raw';

export const CHUNKS: Readonly<Record<string, string>> = {
  srgb,
  normal_unpack: normalUnpack,
  safe_math: safeMath,
};

export interface ShaderFile {
  name: string;
  source: string;
}

export const CUBE_VERTEX: ShaderFile = { name: 'cube.vert', source: cubeVertex };
export const CUBE_FRAGMENT: ShaderFile = { name: 'cube.frag', source: cubeFragment };

export const OVERLAY_VERTEX: ShaderFile = { name: 'overlay.vert', source: overlayVertex };
export const OVERLAY_FRAGMENT: ShaderFile = { name: 'overlay.frag', source: overlayFragment };
