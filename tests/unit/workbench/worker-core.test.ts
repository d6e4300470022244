/**
 * A DirectX-style map brought to the workbench: the map's Worker (worker-core) guesses its
 * green convention as the file came, and with the switch on turns green over before encoding,
 * so the figures are those of the OpenGL-style original.
 */
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../src/assets/test-maps';
import { wavyNormals } from '../../../src/assets/wavy';
import { encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';
import { EncoderClient, type WorkerSource } from '../../../src/workbench/encoder-client';
import type { SourceFile } from '../../../src/workbench/protocol';
import { flipHeldGreen, guessGreen, type HeldMap } from '../../../src/workbench/worker-core';
import { LoopbackWorkerFactory } from '../fakes/loopback-worker';

const sourceOf = (file: SourceFile): WorkerSource => ({ key: {}, file: () => Promise.resolve(file) });

function png(width: number, height: number, rgba: Uint8Array): ArrayBuffer {
  const image = new PNG({ width, height });
  image.data.set(rgba);
  return new Uint8Array(PNG.sync.write(image)).buffer;
}

/** The same texels with green turned over, as a DirectX-convention tool writes the map. */
function greenDown(rgba: Uint8Array): Uint8Array {
  const out = rgba.slice();
  for (let i = 1; i < out.length; i += 4) out[i] = 255 - out[i];
  return out;
}

describe('a DirectX-style map brought to the workbench', () => {
  const side = 96;
  const original = encodeNormalsRGBA8(testMap('bumps', side));
  const asOpenGL: SourceFile = { kind: 'image', name: 'bumps-gl.png', bytes: png(side, side, original) };
  const asDirectX = (flipGreen: boolean): SourceFile => ({
    kind: 'image',
    name: 'bumps-dx.png',
    bytes: png(side, side, greenDown(original)),
    flipGreen,
  });

  it('is guessed DirectX as it came (switch on or off), the original OpenGL', async () => {
    const client = new EncoderClient(new LoopbackWorkerFactory().create);
    const gl = await client.load(sourceOf(asOpenGL));
    expect(gl.green?.convention).toBe('opengl');
    for (const flip of [false, true]) {
      const dx = await client.load(sourceOf(asDirectX(flip)));
      expect(dx.green?.convention, `switch ${flip ? 'on' : 'off'}`).toBe('directx');
      expect(dx.green?.confidence).toBeCloseTo(gl.green!.confidence, 2);
      expect(dx.green!.confidence).toBeGreaterThan(0.5);
    }
    // The built-in maps are OpenGL-style by construction: no guess.
    expect((await client.load(sourceOf({ kind: 'built-in', id: 'wavy', name: 'wavy', width: 64, height: 64 }))).green).toBeNull();
    client.cancel();
  });

  it('with green flipped before encoding gives the original’s figures; without, other ones', async () => {
    const client = new EncoderClient(new LoopbackWorkerFactory().create, { helpers: 1 });
    for (const format of ['bc1', 'bc5'] as const) {
      const reference = await client.analyse(sourceOf(asOpenGL), format, 'fast');
      const flipped = await client.analyse(sourceOf(asDirectX(true)), format, 'fast');
      const unflipped = await client.analyse(sourceOf(asDirectX(false)), format, 'fast');
      // Turning an 8-bit channel over twice (255 − g) is exact: the same texels, so the same figures (to rounding).
      expect(flipped.stats.mean).toBeCloseTo(reference.stats.mean, 9);
      expect(flipped.stats.max).toBeCloseTo(reference.stats.max, 9);
      expect(flipped.stats.p99).toBeCloseTo(reference.stats.p99, 9);
      // The control: the error is measured against the file as read, so it says nothing of the
      // convention; but the texture differs, which is the point of flipping.
      expect(Buffer.from(unflipped.dds).equals(Buffer.from(reference.dds)), `${format}: unflipped bytes differ`).toBe(false);
      expect(Buffer.from(flipped.dds).equals(Buffer.from(reference.dds)), `${format}: flipped bytes equal`).toBe(true);
    }
    client.cancel();
  }, 60_000);

  it('reads a big map every k-th texel and still tells; flipping held normals turns the guess', () => {
    const field = wavyNormals(1100, 1100);
    const map: HeldMap = { kind: 'normals', width: field.width, height: field.height, normals: field.normals };
    const asMade = guessGreen(map);
    expect(asMade.convention).toBe('opengl');
    flipHeldGreen(map);
    expect(guessGreen(map)).toEqual({ convention: 'directx', confidence: expect.closeTo(asMade.confidence, 6) });
  });

  it('turns y over where each layout keeps it: green, or alpha for ARM’s ASTC layout', () => {
    const rgba = new Uint8Array([10, 20, 30, 40]);
    const green: HeldMap = { kind: 'rgba', layout: 'xy-rg', width: 1, height: 1, rgba: rgba.slice() };
    const alpha: HeldMap = { kind: 'rgba', layout: 'xy-ra', width: 1, height: 1, rgba: rgba.slice() };
    flipHeldGreen(green);
    flipHeldGreen(alpha);
    expect([...green.rgba]).toEqual([10, 235, 30, 40]);
    expect([...alpha.rgba]).toEqual([10, 20, 30, 215]);
  });
});
