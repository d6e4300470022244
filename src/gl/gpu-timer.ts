/**
 * GPU time of some draws. With EXT_disjoint_timer_query_webgl2, a TIME_ELAPSED query around the
 * draws (read back a few frames later, and thrown away if the GPU reports a disjoint period);
 * without it, the CPU's clock from the first draw until a one-pixel readPixels of what they drew
 * returns. The method is always returned, so a table never mixes the two without saying so.
 *
 * Why not gl.finish() for the fallback: Chromium implements WebGL's finish() as a flush
 * (Blink's WebGLRenderingContextBase::finish: "Intentionally a flush, not a finish"), so it
 * returns before the GPU has done anything and a "time to finish" measures only the CPU's
 * submission. A readPixels cannot return before the draws that wrote the pixel are done.
 *
 * The fallback measures more than the GPU's work: the CPU's own submission and the round trip
 * to the browser's GPU process are in it. Nothing here corrects for that; a harness that times
 * it measures that overhead on its own (src/measure/probes.ts, the empty probe) and shows it.
 */
export type TimingMethod = 'timer-query' | 'cpu-readback';

export interface Timing {
  ms: number;
  method: TimingMethod;
}

export interface TimeOptions {
  /**
   * Waits until the draws are done (the fallback's end point): by default a one-pixel
   * readPixels of the framebuffer bound when the draws return.
   */
  sync?: () => void;
  /** How often a batch spoilt by a disjoint period is timed again before falling back. */
  tries?: number;
}

const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

/** EXT_disjoint_timer_query_webgl2's constants (the DOM types have no interface for it). */
interface TimerQueryExtension {
  readonly TIME_ELAPSED_EXT: GLenum;
  readonly GPU_DISJOINT_EXT: GLenum;
}

function timerExtension(gl: WebGL2RenderingContext): TimerQueryExtension | null {
  return gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExtension | null;
}

/** Which method `timeDraws` and `timeEach` will use in this context. */
export function timingMethod(gl: WebGL2RenderingContext): TimingMethod {
  return timerExtension(gl) ? 'timer-query' : 'cpu-readback';
}

const pixel = new Uint8Array(4);

/** Reads one pixel of the bound framebuffer: returns only once everything drawn into it is done. */
export function readOnePixel(gl: WebGL2RenderingContext): void {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
}

function cpuReadback(draw: () => void, sync: () => void): Timing {
  sync(); // earlier work must not land inside the time
  const started = performance.now();
  draw();
  sync();
  return { ms: performance.now() - started, method: 'cpu-readback' };
}

/**
 * Times each of `draws` on its own, in the order given, one query each, submitted back to back
 * (the GPU runs them in order, so each query holds its own draws only) and read back together.
 * A disjoint period (the GPU was interrupted) spoils every query in flight: the batch is timed
 * again, at most `tries` times, before falling back to the CPU's clock.
 */
export async function timeEach(gl: WebGL2RenderingContext, draws: ReadonlyArray<() => void>, options: TimeOptions = {}): Promise<Timing[]> {
  const ext = timerExtension(gl);
  const sync = options.sync ?? (() => readOnePixel(gl));
  for (let attempt = 0; ext && attempt < (options.tries ?? 3); attempt++) {
    const queries: WebGLQuery[] = [];
    try {
      gl.getParameter(ext.GPU_DISJOINT_EXT); // reading clears the flag left by earlier work
      for (const draw of draws) {
        const query = gl.createQuery();
        if (!query) break;
        queries.push(query);
        gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
        draw();
        gl.endQuery(ext.TIME_ELAPSED_EXT);
        gl.flush(); // start the work now; the next draws queue behind it
      }
      if (queries.length < draws.length) break;
      const last = queries[queries.length - 1];
      for (let frame = 0; frame < 600 && !gl.getQueryParameter(last, gl.QUERY_RESULT_AVAILABLE); frame++) await nextFrame();
      if (!queries.every((query) => gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE))) break;
      const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT) as boolean;
      const ns = queries.map((query) => gl.getQueryParameter(query, gl.QUERY_RESULT) as number);
      if (!disjoint && ns.every((n) => n > 0)) return ns.map((n) => ({ ms: n / 1e6, method: 'timer-query' }));
    } finally {
      for (const query of queries) gl.deleteQuery(query);
    }
  }
  return draws.map((draw) => cpuReadback(draw, sync));
}

/** GPU time of one batch of draws (see `timeEach`). */
export async function timeDraws(gl: WebGL2RenderingContext, draw: () => void, options: TimeOptions = {}): Promise<Timing> {
  const [timing] = await timeEach(gl, [draw], options);
  return timing;
}
