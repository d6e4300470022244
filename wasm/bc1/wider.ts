/**
 * The polishing search's wider starts, as src/texture/codecs/bc1/bc1-wider-search.ts has them:
 * libsquish's cluster fit on quantised pairs, the two texels farthest apart, and a pattern search
 * of moves of 8, 4, 2 and 1 codes (one end's channel, both ends together, the two apart and together).
 */
import { quantisedClusterFit, quantisedEnds } from './quantised';
import { consider, considerEndpoints, fitMode, FIELD_MASKS, FIELD_UNITS } from './search';
import { state, texels, e0, e1 } from './state';

function quantisedClusterCandidate(fourColour: bool): void {
  if (quantisedClusterFit(fourColour) == Infinity) return;
  for (let c = 0; c < 3; c++) {
    e0[c] = quantisedEnds[c];
    e1[c] = quantisedEnds[3 + c];
  }
  fitMode(fourColour, 2);
}

function farthestPair(): void {
  let far: f64 = -1;
  let a = 0,
    b = 0;
  for (let i = 0; i < 16; i++) {
    for (let j = i + 1; j < 16; j++) {
      const dr = texels[3 * i] - texels[3 * j],
        dg = texels[3 * i + 1] - texels[3 * j + 1],
        db = texels[3 * i + 2] - texels[3 * j + 2];
      const d = state.w0 * dr * dr + state.w1 * dg * dg + state.w2 * db * db;
      if (d > far) {
        far = d;
        a = i;
        b = j;
      }
    }
  }
  for (let c = 0; c < 3; c++) {
    e0[c] = texels[3 * a + c];
    e1[c] = texels[3 * b + c];
  }
  considerEndpoints(true, true);
  considerEndpoints(false, true);
}

function patternSearch(): void {
  for (let step = 8; step >= 1; step >>= 1) {
    for (let round = 0; round < 16; round++) {
      const before = state.bestError;
      for (let f = 0; f < 3; f++) {
        const mask = FIELD_MASKS[f];
        const unit = FIELD_UNITS[f] * step;
        for (let direction = -1; direction <= 1; direction += 2) {
          const c0 = state.bestColour0,
            c1 = state.bestColour1;
          const up0 = (c0 & mask) + direction * unit,
            up1 = (c1 & mask) + direction * unit;
          const down0 = (c0 & mask) - direction * unit,
            down1 = (c1 & mask) - direction * unit;
          const in0 = up0 >= 0 && up0 <= mask,
            in1 = up1 >= 0 && up1 <= mask;
          if (in0) consider((c0 & ~mask) | up0, c1, true);
          if (in1) consider(c0, (c1 & ~mask) | up1, true);
          if (in0 && in1) consider((c0 & ~mask) | up0, (c1 & ~mask) | up1, true);
          if (in0 && down1 >= 0 && down1 <= mask) consider((c0 & ~mask) | up0, (c1 & ~mask) | down1, true);
          if (in1 && down0 >= 0 && down0 <= mask) consider((c0 & ~mask) | down0, (c1 & ~mask) | up1, true);
        }
      }
      if (!(state.bestError < before)) break;
    }
  }
}

/** All the starts, each refitted if it wins, then the pattern search from the best. */
export function widerSearch(): void {
  quantisedClusterCandidate(true);
  quantisedClusterCandidate(false);
  farthestPair();
  patternSearch();
}
