/**
 * `npm run encode -- <in.png|jpg> --format bc1|bc1-xy|bc3n|bc5|rgba8|etc2|etc2-xy|eac-rg [--quality fast|high] [--chain averaged-renormalised|from-source|xy-filtered|…] [--no-mips] [--container dds|ktx2] -o <out.dds|out.ktx2>`
 *
 * The container follows the output's extension (.ktx2 → KTX2, otherwise DDS) unless
 * --container says; ETC2 and EAC have no DDS code, so they go in KTX2 only.
 *
 * The course's GIMP steps on the command line, for the C++ projects: reads an OpenGL-convention
 * normal map, encodes it with the lesson's encoder and writes a DDS (bc1 and bc1-xy as FourCC
 * DXT1, bc3n as DXT5 with x in alpha and y in green, bc5 as ATI2, rgba8 uncompressed). Prints
 * the angular error against the input and the time taken. Bad input: a message and exit code 1.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import jpeg from 'jpeg-js';
import { PNG } from 'pngjs';
import { canWriteDDS, writeTextureFile, type TextureContainer } from '../src/texture/containers/texture-file';
import { compareNormals } from '../src/texture/normals/normal-error';
import { decodeNormalLevel, encodeNormalMap, NORMAL_FORMATS } from '../src/texture/normal-codec';
import { isNormalFormat, MADE_ELSEWHERE, NORMAL_FORMAT_NAMES } from '../src/texture/normal-formats/registry';
import { detectGreenConvention, flipGreen } from '../src/texture/normals/green-convention';
import { decodeNormalsRGBA8 } from '../src/texture/normals/normal-map';
import { MIP_CHAIN_IDS, type MipChainId } from '../src/texture/normals/mip-chains';
import { defaultThreads, encodeOnThreads } from './lib/encode-pool';
import '../src/i18n/sections'; // every text, for the messages this tool prints

const USAGE = `usage: npm run encode -- <in.png|in.jpg> --format ${NORMAL_FORMAT_NAMES.filter((name) => !MADE_ELSEWHERE.has(name)).join('|')} [--quality fast|high] [--metric mean|worst] [--threads N] [--chain ${MIP_CHAIN_IDS.join('|')}] [--no-mips] [--container dds|ktx2] [--flip-green] -o <out.dds|out.ktx2>`;
const MAX_SIDE = 16384;

class UsageError extends Error {}

function decodeImage(bytes: Uint8Array, name: string): { width: number; height: number; rgba: Uint8Array } {
  const isPNG = bytes[0] === 0x89 && bytes[1] === 0x50 && bytes[2] === 0x4e && bytes[3] === 0x47;
  const isJPEG = bytes[0] === 0xff && bytes[1] === 0xd8;
  try {
    if (isPNG) {
      const png = PNG.sync.read(Buffer.from(bytes));
      return { width: png.width, height: png.height, rgba: new Uint8Array(png.data) };
    }
    if (isJPEG) {
      const image = jpeg.decode(bytes, { useTArray: true, formatAsRGBA: true, maxResolutionInMP: 270, maxMemoryUsageInMB: 2048 });
      return { width: image.width, height: image.height, rgba: image.data };
    }
  } catch (error) {
    throw new UsageError(`${name} could not be decoded: ${error instanceof Error ? error.message : String(error)}`);
  }
  throw new UsageError(`${name} is neither a PNG nor a JPEG file.`);
}

async function main(argv: string[]): Promise<void> {
  let parsed;
  try {
    parsed = parseArgs({
      args: argv,
      allowPositionals: true,
      options: {
        format: { type: 'string', short: 'f' },
        quality: { type: 'string', short: 'q', default: 'high' },
        'no-mips': { type: 'boolean', default: false },
        'flip-green': { type: 'boolean', default: false },
        output: { type: 'string', short: 'o' },
        container: { type: 'string' },
        metric: { type: 'string', default: 'mean' },
        threads: { type: 'string' },
        chain: { type: 'string', default: 'averaged-renormalised' },
        help: { type: 'boolean', short: 'h', default: false },
      },
    });
  } catch (error) {
    throw new UsageError(`${error instanceof Error ? error.message : String(error)}\n${USAGE}`);
  }
  const { values, positionals } = parsed;
  if (values.help) {
    console.log(USAGE);
    return;
  }
  if (positionals.length !== 1) throw new UsageError(`Give exactly one input image.\n${USAGE}`);
  const format = values.format;
  if (!isNormalFormat(format)) throw new UsageError(`--format must be one of ${NORMAL_FORMAT_NAMES.join(', ')}.\n${USAGE}`);
  if (format === 'astc')
    throw new UsageError(
      'The lesson has no ASTC encoder: ASTC maps are made by ARM’s astcenc, as npm run assets does (astcenc -cl map.png map.astc 4x4 -medium -normal).',
    );
  const quality = values.quality;
  if (quality !== 'fast' && quality !== 'high') throw new UsageError('--quality must be fast or high.');
  if (!values.output) throw new UsageError(`Name the output with -o out.dds.\n${USAGE}`);
  const objective = values.metric;
  if (objective !== 'mean' && objective !== 'worst') throw new UsageError('--metric must be mean or worst.');
  const chain = values.chain as MipChainId;
  if (!MIP_CHAIN_IDS.includes(chain)) throw new UsageError(`--chain must be one of ${MIP_CHAIN_IDS.join(', ')}.`);
  const threadsGiven = values.threads === undefined ? undefined : Number(values.threads);
  if (threadsGiven !== undefined && (!Number.isInteger(threadsGiven) || threadsGiven < 1 || threadsGiven > 64))
    throw new UsageError('--threads must be a whole number from 1 to 64.');
  const container = (values.container ?? (/\.ktx2$/i.test(values.output) ? 'ktx2' : 'dds')) as TextureContainer;
  if (container !== 'dds' && container !== 'ktx2') throw new UsageError('--container must be dds or ktx2.');
  if (container === 'dds' && !canWriteDDS(NORMAL_FORMATS[format].texture)) {
    throw new UsageError(
      `${NORMAL_FORMATS[format].label} has no DDS code that tools agree on: write KTX2 (--container ktx2 or -o ${values.output.replace(/\.[^./]*$/, '')}.ktx2).`,
    );
  }

  const input = positionals[0];
  let bytes: Uint8Array;
  try {
    bytes = new Uint8Array(readFileSync(input));
  } catch {
    throw new UsageError(`Cannot read ${input}.`);
  }
  const { width, height, rgba } = decodeImage(bytes, input);
  if (width < 1 || height < 1 || width > MAX_SIDE || height > MAX_SIDE)
    throw new UsageError(`${input} is ${width}×${height}; each side must be 1 to ${MAX_SIDE}.`);

  const read = decodeNormalsRGBA8(rgba, width, height, 'rgb');
  // A guess, from the map's slopes, whether green points up (OpenGL, what the lesson expects) or down.
  const green = detectGreenConvention(read);
  console.log(
    `green: ${green.message}${values['flip-green'] ? ' Flipping green (--flip-green).' : green.convention === 'directx' ? ' Add --flip-green to flip it.' : ''}`,
  );
  const source = values['flip-green'] ? flipGreen(read) : read;
  // Starting a thread costs a second or two (tsx compiles the encoder in each): by default only
  // maps of 2048² and more, where that is small against the encode, go to every core.
  // Only the lab's own chain is made band by band; another is made on one thread.
  const threads = chain !== 'averaged-renormalised' ? 1 : (threadsGiven ?? (width * height >= 2048 * 2048 ? defaultThreads() : 1));
  if (threads === 1 && (threadsGiven ?? 1) > 1) console.log(`--chain ${chain}: made on one thread.`);
  const started = performance.now();
  // One thread encodes here; more split the map into bands of rows (the same bytes).
  const image =
    threads === 1
      ? encodeNormalMap(source, { format, quality, objective, chain, mips: !values['no-mips'] })
      : await encodeOnThreads(source, { format, quality, objective, threads, mips: !values['no-mips'] });
  const seconds = (performance.now() - started) / 1000;
  const dds = writeTextureFile(image, container);
  writeFileSync(values.output, dds);

  const report = compareNormals(source, decodeNormalLevel(image.levels[0].data, width, height, format));
  const s = report.stats;
  const texels = image.levels.reduce((sum, level) => sum + level.width * level.height, 0);
  console.log(
    `${input} → ${values.output}: ${NORMAL_FORMATS[format].label}, ${quality}, --metric ${objective}, ${width}×${height}, ${image.levels.length} level(s), ${container.toUpperCase()}, ${dds.byteLength} bytes`,
  );
  console.log(
    `angular error of level 0 (degrees): mean ${s.mean.toFixed(3)}  rms ${s.rms.toFixed(3)}  p99 ${s.p99.toFixed(3)}  max ${s.max.toFixed(3)}`,
  );
  console.log(
    `encoded in ${seconds.toFixed(2)} s (${(texels / seconds / 1e6).toFixed(2)} MPix/s, all levels, ${threads} thread${threads === 1 ? '' : 's'})`,
  );
}

main(process.argv.slice(2)).catch((error: unknown) => {
  console.error(`encode: ${error instanceof Error ? error.message : String(error)}`);
  process.exit(1);
});
