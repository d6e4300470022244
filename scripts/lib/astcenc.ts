/**
 * ARM's astcenc (Debian package `astcenc`, 4.x) as `npm run assets` and the tests use it: the
 * lesson has no ASTC encoder nor CPU decoder of its own, so the shipped ASTC maps are astcenc's,
 * and their figures are measured on astcenc's own decode (`-dl`).
 *
 * Each mip level (made from the float normals as for every format, src/texture/normals/normal-map.ts)
 * is written as an 8-bit PNG of the normals (x, y, z in red, green, blue) and compressed with
 * `astcenc -cl level.png level.astc 4x4 -medium -normal -j 1`. `-normal` is ARM's recipe for
 * normal maps: it swizzles the input to x in red, green and blue and y in alpha (`-esw rrrg`),
 * so that ASTC's luminance + alpha endpoint modes code the two values, and it measures the
 * error as the angle of the normal rebuilt from them; z is dropped and the shader rebuilds it
 * (layout `xy-ra`). One thread (`-j 1`) so that the bytes never depend on the machine's cores.
 *
 * The picture is turned over before it is compressed (each level's rows bottom first): an ASTC
 * block cannot be turned over without decoding it, so the file holds the blocks in GL's order
 * already (KTXorientation "ru", `rowsBottomUp`) and the page uploads them as they are.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join } from 'node:path';
import { PNG } from 'pngjs';
import { readASTCFile, writeASTCFile } from '../../src/texture/containers/astc-file';
import type { DDSImage } from '../../src/texture/containers/dds';
import { flipLevelVertically } from '../../src/texture/flip';
import { encodeNormalsRGBA8, normalMipChain, type NormalField } from '../../src/texture/normals/normal-map';

/** The astcenc the scripts run; $ASTCENC overrides the one on the PATH. */
export function astcencPath(): string | null {
  const named = process.env.ASTCENC;
  if (named) return existsSync(named) ? named : null;
  for (const dir of (process.env.PATH ?? '').split(delimiter)) {
    const candidate = join(dir, 'astcenc');
    if (dir && existsSync(candidate)) return candidate;
  }
  return null;
}

/** Thrown when astcenc is needed and not there: what to install. */
export class AstcencMissing extends Error {
  override readonly name = 'AstcencMissing';
  constructor() {
    super(
      'astcenc is not installed: the lesson’s ASTC maps are made by ARM’s astcenc. Install it (Debian: apt-get install astcenc, as .ci/run does) or set ASTCENC to its path.',
    );
  }
}

function tool(): string {
  const path = astcencPath();
  if (!path) throw new AstcencMissing();
  return path;
}

function withTemp<T>(work: (dir: string) => T): T {
  const dir = mkdtempSync(join(tmpdir(), 'nml-astcenc-'));
  try {
    return work(dir);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

function writePNG(path: string, rgba: Uint8Array, width: number, height: number): void {
  const image = new PNG({ width, height, colorType: 6 });
  image.data = Buffer.from(rgba);
  writeFileSync(path, PNG.sync.write(image, { colorType: 6 }));
}

/** The normals as astcenc compresses them: every level, rows bottom first, in GL's order (see above). */
export function encodeASTCNormalMap(field: NormalField): DDSImage {
  const astcenc = tool();
  return withTemp((dir) => {
    const levels = normalMipChain(field).map((level, i) => {
      const png = join(dir, `level${i}.png`),
        astc = join(dir, `level${i}.astc`);
      writePNG(png, flipLevelVertically('rgba8', level.width, level.height, encodeNormalsRGBA8(level)), level.width, level.height);
      execFileSync(astcenc, ['-cl', png, astc, '4x4', '-medium', '-normal', '-j', '1', '-silent']);
      const image = readASTCFile(new Uint8Array(readFileSync(astc)));
      return { width: level.width, height: level.height, data: new Uint8Array(image.levels[0].data) };
    });
    return { format: 'astc', width: field.width, height: field.height, levels, srgb: false, rowsBottomUp: true };
  });
}

/**
 * Level 0 of an ASTC image as astcenc decodes it (`-dl`, no swizzle: the stored channels, x in
 * red/green/blue and y in alpha for `-normal` files), RGBA8, rows top first whichever way the
 * image's rows run.
 */
export function decodeASTCLevel0(image: DDSImage): Uint8Array {
  const astcenc = tool();
  const { width, height, data } = image.levels[0];
  return withTemp((dir) => {
    const astc = join(dir, 'level.astc'),
      png = join(dir, 'level.png');
    writeFileSync(astc, writeASTCFile({ format: 'astc', width, height, srgb: false, levels: [{ width, height, data }] }));
    execFileSync(astcenc, ['-dl', astc, png, '-j', '1', '-silent']);
    const decoded = PNG.sync.read(readFileSync(png));
    const rgba = new Uint8Array(decoded.data);
    return image.rowsBottomUp ? flipLevelVertically('rgba8', width, height, rgba) : rgba;
  });
}
