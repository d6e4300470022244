/**
 * GPU time of some draws. With EXT_disjoint_timer_query_webgl2, a TIME_ELAPSED query around the
 * draws (read back a few frames later, and thrown away if the GPU reports a disjoint period);
 * without it, the CPU time from the first draw to gl.finish(). The method is always returned, so
 * a table never mixes the two without saying so.
 *
 * The fallback measures more than the GPU's work: the CPU's own submission and the round trip
 * of gl.finish() through the browser's GPU process are in it. Nothing here corrects for that;
 * a harness that times it measures that overhead on its own (src/measure/probes.ts, the empty
 * probe) and shows it.
 */
export type TimingMethod = 'timer-query' | 'cpu-finish';

export interface Timing {
  ms: number;
  method: TimingMethod;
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
  return timerExtension(gl) ? 'timer-query' : 'cpu-finish';
}

function cpuFinish(gl: WebGL2RenderingContext, draw: () => void): Timing {
  gl.finish();
  const started = performance.now();
  draw();
  gl.finish();
  return { ms: performance.now() - started, method: 'cpu-finish' };
}

/**
 * Times each of `draws` on its own, in the order given, one query each, submitted back to back
 * (the GPU runs them in order, so each query holds its own draws only) and read back together.
 * A disjoint period (the GPU was interrupted) spoils every query in flight: the batch is timed
 * again, at most `tries` times, before falling back to the CPU.
 */
export async function timeEach(gl: WebGL2RenderingContext, draws: ReadonlyArray<() => void>, tries = 3): Promise<Timing[]> {
  const ext = timerExtension(gl);
  for (let attempt = 0; ext && attempt < tries; attempt++) {
    const queries: WebGLQuery[] = [];
    try {
      gl.finish(); // earlier work must not land inside the first query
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
  return draws.map((draw) => cpuFinish(gl, draw));
}

/** GPU time of one batch of draws (see `timeEach`). */
export async function timeDraws(gl: WebGL2RenderingContext, draw: () => void): Promise<Timing> {
  const [timing] = await timeEach(gl, [draw]);
  return timing;
}
