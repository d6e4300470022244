/**
 * What the renderer tells the page: how each map reached the GPU, what the shaders say, and
 * whether the context is there. Computed from a frame's programs and textures, as plain data.
 */
import { missingUniforms, type ShaderCompileError } from '../gl/program';
import type { UploadedTexture } from '../gl/texture';
import type { Diagnostic } from '../shader/info-log';
import type { DeviceProfile } from '../devices/device-profiles';
import { samplerClashes } from '../shader/uniforms';
import type { ProgramLookup } from './program-cache';
import type { Pass } from './scene';
import type { PassTextures } from './texture-cache';

export interface RendererStatus {
  /** How each pass's normal map reached the GPU, in pass order; null for a pass that reads none. */
  normalMaps: Array<UploadedTexture | null>;
  /** Uniforms the app sets that the programs do not declare. */
  missingUniforms: string[];
  /** Why the current shader does not build, or null. Meanwhile the last good program keeps drawing. */
  error: ShaderCompileError | null;
  /** True while the step's own shader draws in place of a text that does not build (nothing of it built before). */
  fallback: boolean;
  /** Compiler warnings of the programs drawing now. */
  warnings: Diagnostic[];
  /** Active samplers that read the same texture unit: [sampler, sampler, unit]. */
  samplerClashes: Array<[string, string, number]>;
  /** Compile + link time of the last program built, ms. */
  lastBuildMs: number | null;
  contextLost: boolean;
  /** The device the context stands in for (its missing extensions hidden); none: this browser as it is. */
  device?: DeviceProfile;
}

/** What the renderer says before its first frame: nothing drawn, nothing wrong (a fresh object each time). */
export const noStatus = (): RendererStatus => ({
  normalMaps: [],
  missingUniforms: [],
  error: null,
  fallback: false,
  warnings: [],
  samplerClashes: [],
  lastBuildMs: null,
  contextLost: false,
});

/** The answer to one compile request, for that very text. */
export interface CompileAnswer {
  error: ShaderCompileError | null;
  warnings: Diagnostic[];
  /** Compile + link time when something was built just now; null when every program came from the cache. */
  buildMs: number | null;
  /** True when the step's own shader draws in place of this text. */
  fallback: boolean;
}

/** The status after a frame of `passes` drawn with these programs and textures. */
export function statusOf(
  passes: readonly Pass[],
  lookups: readonly ProgramLookup[],
  textures: readonly PassTextures[],
  previous: RendererStatus,
): RendererStatus {
  const programs = lookups.flatMap((lookup) => (lookup.entry ? [lookup.entry] : []));
  const fresh = lookups.find((lookup) => lookup.fresh)?.entry;
  return {
    normalMaps: textures.map((t) => t.normalMap),
    missingUniforms: [
      ...new Set(
        passes.flatMap((pass, i) => {
          const entry = lookups[i].entry;
          return entry ? missingUniforms(entry, pass.uniforms) : [];
        }),
      ),
    ],
    error: lookups.find((lookup) => lookup.error)?.error ?? null,
    fallback: lookups.some((lookup) => lookup.fallback),
    // Only what was read: a frame does not wait for the logs (Renderer reads them after it).
    warnings: programs.flatMap((entry) => entry.logs.known ?? []),
    samplerClashes: programs.flatMap((entry) => samplerClashes(entry.samplerUnits)),
    lastBuildMs: fresh ? fresh.buildMs : previous.lastBuildMs,
    contextLost: false,
    device: previous.device,
  };
}

/** Warnings compared by what they say, not by count: another cached program may warn as often about something else. */
const warningText = (warnings: readonly Diagnostic[]) =>
  warnings.map((w) => `${w.at?.file ?? ''}:${w.at?.line ?? ''}:${w.message}`).join('\n');

export function sameStatus(a: RendererStatus, b: RendererStatus): boolean {
  return (
    a.error === b.error &&
    a.device === b.device &&
    a.fallback === b.fallback &&
    a.contextLost === b.contextLost &&
    a.lastBuildMs === b.lastBuildMs &&
    warningText(a.warnings) === warningText(b.warnings) &&
    a.samplerClashes.join('|') === b.samplerClashes.join('|') &&
    a.normalMaps.length === b.normalMaps.length &&
    a.normalMaps.every((t, i) => t === b.normalMaps[i]) &&
    a.missingUniforms.join('\n') === b.missingUniforms.join('\n')
  );
}
