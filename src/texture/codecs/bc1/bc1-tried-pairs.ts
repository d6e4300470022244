/**
 * The endpoint pairs tried in one block, as colour0 << 16 | colour1. A pair tried before cannot
 * win again: its error is what it was (or, stopped early, at least what was then the best), and
 * the best only falls. `high` reaches about a fifth of its pairs twice (the refits, the cluster
 * fit's splits and the 565 search land on the same pairs), so it skips them, with the same
 * bytes. An open-addressing set of 512 slots, cleared in O(1) by a new generation per block.
 */
export class TriedPairs {
  private readonly keys = new Int32Array(512);
  private readonly stamps = new Int32Array(512);
  private stamp = 0;
  private count = 0;

  clear(): void {
    this.stamp++;
    this.count = 0;
  }

  /** Whether `key` was added since the last clear; adds it if not (until the set is 3/4 full). */
  has(key: number): boolean {
    const keys = this.keys,
      stamps = this.stamps,
      stamp = this.stamp;
    for (let slot = Math.imul(key, 0x9e3779b1) >>> 23; ; slot = (slot + 1) & 511) {
      if (stamps[slot] !== stamp) {
        if (this.count < 384) {
          stamps[slot] = stamp;
          keys[slot] = key;
          this.count++;
        }
        return false;
      }
      if (keys[slot] === key) return true;
    }
  }
}
