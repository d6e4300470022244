/**
 * Frames the measurements ask the renderer for: the scene drawn with a variant's defines, timed
 * on the GPU (src/gl/gpu-timer.ts). The renderer only draws; what is timed, and how often, is
 * decided here.
 */
import { timeDraws, type Timing } from '../gl/gpu-timer';
import type { Renderer } from '../scene/renderer';

/**
 * GPU time of `draws` frames of the scene drawn with extra defines (an accuracy variant), into
 * the canvas's framebuffer; the renderer is then asked for an ordinary frame to put the scene back.
 */
export async function timeVariant(renderer: Renderer, defines: Readonly<Record<string, boolean>>, draws: number): Promise<Timing> {
  try {
    const frame = renderer.frame({ defines });
    frame.draw(); // warm-up: uploads, compilation, caches
    return await timeDraws(frame.gl, () => {
      for (let i = 0; i < draws; i++) frame.draw();
    });
  } finally {
    renderer.requestFrame();
  }
}
