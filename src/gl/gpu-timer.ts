/**
 * GPU time of some draws. With EXT_disjoint_timer_query_webgl2, a TIME_ELAPSED query around the
 * draws (read back a few frames later, and thrown away if the GPU reports a disjoint period);
 * without it, the CPU time from the first draw to gl.finish(). The method is always returned, so
 * a table never mixes the two without saying so.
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

export async function timeDraws(gl: WebGL2RenderingContext, draw: () => void): Promise<Timing> {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExtension | null;
  if (ext) {
    const query = gl.createQuery();
    if (query) {
      gl.finish(); // earlier work must not land inside the query
      gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
      draw();
      gl.endQuery(ext.TIME_ELAPSED_EXT);
      for (let frame = 0; frame < 120; frame++) {
        await nextFrame();
        if (gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) {
          const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT) as boolean;
          const ns = gl.getQueryParameter(query, gl.QUERY_RESULT) as number;
          gl.deleteQuery(query);
          if (!disjoint && ns > 0) return { ms: ns / 1e6, method: 'timer-query' };
          break;
        }
      }
      gl.deleteQuery(query);
    }
  }
  gl.finish();
  const started = performance.now();
  draw();
  gl.finish();
  return { ms: performance.now() - started, method: 'cpu-finish' };
}
