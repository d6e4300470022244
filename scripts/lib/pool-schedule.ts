/**
 * The encode pools' way of sharing bands, replayed on measured band costs: what wall time a pool
 * of N threads would take for costs measured on one. Two policies, each the pool's own:
 *
 * - the command line's (scripts/lib/encode-pool.ts): band 0..N−1 to threads 0..N−1, then each
 *   next band, in order, to the thread that comes back first; the main thread only posts;
 * - the page's (src/workbench/worker-core.ts, Helpers.run): the same order, but every band
 *   goes out from, and comes back to, the map's Worker, which is one thread: it copies a band's
 *   rows before sending it and folds each band that comes back into the variant (BandJoin.add)
 *   before sending that helper its next, one message at a time, in the order they arrive.
 *
 * No thread here waits for a core: the replay is of a machine with a core for every thread.
 */

/** What a pool's run costs, in any one unit of time (the callers use milliseconds). */
export interface PoolCosts {
  /** Each band's work on its thread, in band order. */
  bands: readonly number[];
  /** A message's way from one thread to another (each band travels out and back). */
  message: number;
  /** Before the first band goes out (the command line's copy of the normals into shared memory). */
  before: number;
  /** After the last band is back (the stitch: joining the bands and encoding the small levels). */
  after: number;
}

/** The page's map's Worker's own work per band: copying its rows out and folding it in. */
export interface PageCosts extends PoolCosts {
  send: readonly number[];
  join: readonly number[];
}

export interface Schedule {
  /** From the start to the stitch's end. */
  wall: number;
  /** When each band starts and which thread runs it. */
  starts: number[];
  threadOf: number[];
}

/** The command line's pool with `threads` threads (no more are used than there are bands). */
export function scheduleInOrder(costs: PoolCosts, threads: number): Schedule {
  const n = costs.bands.length;
  const used = Math.max(1, Math.min(Math.floor(threads), n));
  // When each thread's last band is back at the main thread.
  const back = new Array<number>(used).fill(costs.before);
  const starts: number[] = [],
    threadOf: number[] = [];
  for (let b = 0; b < n; b++) {
    // The thread back first takes the next band (a tie: the lower index; the wall is the same either way).
    let t = 0;
    for (let i = 1; i < used; i++) if (back[i] < back[t]) t = i;
    const start = back[t] + costs.message;
    starts.push(start);
    threadOf.push(t);
    back[t] = start + costs.bands[b] + costs.message;
  }
  return { wall: (n === 0 ? costs.before : Math.max(...back)) + costs.after, starts, threadOf };
}

/**
 * The page's pool with `helpers` helpers; none: the map's Worker makes every band itself, in
 * order (its rows copied out all the same), and folds each in as it is made.
 */
export function schedulePage(costs: PageCosts, helpers: number): Schedule {
  const n = costs.bands.length;
  const starts: number[] = [],
    threadOf: number[] = [];
  if (helpers < 1 || n === 0) {
    let clock = costs.before;
    for (let b = 0; b < n; b++) {
      clock += costs.send[b]; // its rows copied out of the map, as for a helper
      starts.push(clock);
      threadOf.push(0);
      clock += costs.bands[b] + costs.join[b];
    }
    return { wall: clock + costs.after, starts, threadOf };
  }
  // The map's Worker: busy until `map`; each helper's band in flight and when it is back.
  let map = costs.before,
    next = 0;
  const inFlight: Array<{ band: number; back: number } | null> = [];
  const send = (h: number) => {
    if (next >= n) return void (inFlight[h] = null);
    const band = next++;
    map += costs.send[band];
    starts[band] = map + costs.message;
    threadOf[band] = h;
    inFlight[h] = { band, back: starts[band] + costs.bands[band] + costs.message };
  };
  for (let h = 0; h < Math.floor(helpers); h++) send(h);
  for (;;) {
    // The map's Worker answers the band that came back first (the lower helper on a tie).
    let h = -1;
    inFlight.forEach((f, i) => {
      if (f && (h < 0 || f.back < inFlight[h]!.back)) h = i;
    });
    if (h < 0) break;
    const { band, back } = inFlight[h]!;
    map = Math.max(map, back) + costs.join[band];
    send(h);
  }
  return { wall: map + costs.after, starts, threadOf };
}
