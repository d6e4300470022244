//@shader.lab.header
//@shader.lab.header
//@shader.lab.header
//@shader.lab.header
//@shader.lab.header
//@shader.lab.header
//@shader.lab.header
#ifdef MEDIUMP
precision mediump float; //@shader.lab.mediump
#else
precision highp float;
#endif

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;
in float v_bitangentSign;
in vec3 v_worldPosition;

out vec4 fragColor;

#if defined(GBUFFER)
//@shader.lab.gbuffer
//@shader.lab.gbuffer
in vec3 v_objectNormal;

void main() {
  fragColor = vec4(v_uv, v_objectNormal.x * 4.0 + v_objectNormal.y * 2.0 + v_objectNormal.z, 1.0);
}

#elif defined(ERROR_VIEW)
//@shader.lab.error-view
//@shader.lab.error-view
uniform sampler2D tex_error;

void main() {
  fragColor = vec4(texture(tex_error, v_uv).rgb, 1.0);
}

#else

#ifdef COURSE_SAMPLER_NAME
//@shader.lab.course-slip
//@shader.lab.course-slip
//@shader.lab.course-slip
uniform sampler2D tex_image;
#define COLOUR_TEXTURE tex_image
#else
uniform sampler2D tex_diffuse; //@shader.lab.unit-0
#define COLOUR_TEXTURE tex_diffuse
#endif

#if defined(NORMAL_MAP) || defined(DEBUG_TEXEL)
uniform sampler2D tex_normals; //@shader.lab.unit-1
//@shader.lab.rows-top-down
//@shader.lab.rows-top-down
//@shader.lab.rows-top-down
uniform bool u_normalRowsTopDown;
#ifdef NORMAL_SCALE
uniform float u_normalScale; //@shader.lab.normal-scale-uniform
#endif
#ifdef FORCE_LEVEL
uniform float u_level;   //@shader.lab.level-uniform
#elif defined(LOD_BIAS)
uniform float u_lodBias; //@shader.lab.bias-uniform
#endif
#ifdef TOKSVIG
uniform sampler2D tex_normalLength; //@shader.lab.length-uniform
#endif
#endif

#if defined(DIFFUSE) || defined(DEBUG_N_DOT_L)
uniform vec3 u_lightDirection; //@shader.lab.light-direction
#endif
#ifdef DIFFUSE
uniform float u_ambient;       //@shader.lab.ambient
#endif

#ifdef SPECULAR
uniform vec3 u_cameraPosition; //@shader.shared.world-space
uniform float u_shininess;     //@shader.lab.shininess
#endif

#include <srgb>
#include <normal_unpack>
#include <safe_math>

void main() {
#ifndef DEBUG_VIEW
#ifdef LIGHTING_ONLY
  vec3 albedo = vec3(0.5); //@shader.lab.lighting-only
#else
  vec3 albedo = texture(COLOUR_TEXTURE, v_uv).rgb;
#endif
#endif
  //@shader.lab.renormalise
  //@shader.lab.renormalise
  vec3 N = safeNormalize(v_normal, vec3(0.0, 0.0, 1.0));
#ifdef DEBUG_VIEW
  vec3 geometryNormal = N; //@shader.lab.debug-geometry
#endif

#if defined(NORMAL_MAP) || defined(DEBUG_TANGENT) || defined(DEBUG_BITANGENT)
  //@shader.lab.tangent-frame
#ifdef DERIVATIVE_TBN
  //@shader.lab.derivative-tbn
  //@shader.lab.derivative-tbn
  vec3 dp1 = dFdx(v_worldPosition), dp2 = dFdy(v_worldPosition);
  vec2 duv1 = dFdx(v_uv), duv2 = dFdy(v_uv);
  vec3 dp2perp = cross(dp2, N), dp1perp = cross(N, dp1);
  vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 Bd = dp2perp * duv1.y + dp1perp * duv2.y;
  //@shader.lab.frame-scale
  float frameScale = inversesqrt(max(max(dot(T, T), dot(Bd, Bd)), 1e-30));
  T *= frameScale;
#else
  vec3 T = v_tangent;
#endif
#if !defined(NO_REORTHOGONALIZE) && !defined(DERIVATIVE_TBN)
  //@shader.lab.gram-schmidt
  //@shader.lab.gram-schmidt
  //@shader.lab.gram-schmidt
  T -= N * dot(N, T);
#endif
  //@shader.lab.any-perpendicular
  T = safeNormalize(T, safeNormalize(cross(N, abs(N.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)), vec3(1.0, 0.0, 0.0)));
#ifdef DERIVATIVE_TBN
  vec3 B = safeNormalize(Bd * frameScale, cross(N, T)); //@shader.lab.derivative-handedness
#else
#ifdef IGNORE_HANDEDNESS
  vec3 B = cross(N, T); //@shader.lab.ignore-handedness
#else
  //@shader.lab.bitangent
  vec3 B = v_bitangentSign * cross(N, T);
#endif
#endif
#endif

#if defined(NORMAL_MAP) || defined(DEBUG_TEXEL)
  //@shader.lab.texel-read
  vec2 normalUV = u_normalRowsTopDown ? vec2(v_uv.x, 1.0 - v_uv.y) : v_uv;
#if defined(SAMPLE_LEVEL0)
  vec4 texel = textureLod(tex_normals, normalUV, 0.0); //@shader.lab.level-0
#elif defined(FORCE_LEVEL)
  vec4 texel = textureLod(tex_normals, normalUV, u_level); //@shader.lab.force-level
#elif defined(LOD_BIAS)
  vec4 texel = texture(tex_normals, normalUV, u_lodBias); //@shader.lab.lod-bias
#else
  vec4 texel = texture(tex_normals, normalUV);
#endif
#if defined(NORMAL_XY_AG)
  vec3 n = normalFromXY(texel.ag);            //@shader.lab.dxt5nm
#elif defined(NORMAL_XY_RA)
  //@shader.lab.astc-normal
  vec3 n = normalFromXY(texel.ra);
#elif defined(Z_FROM_XY)
  vec3 n = normalFromXY(texel.rg);            //@shader.lab.z-from-xy
#else
  //@shader.lab.unpack
  //@shader.lab.unpack
#ifdef NO_NORMALIZE
  vec3 n = texel.rgb * 2.0 - 1.0;                                        //@shader.lab.as-it-comes
#else
  vec3 n = safeNormalize(texel.rgb * 2.0 - 1.0, vec3(0.0, 0.0, 1.0));
#endif
#endif
#ifdef NORMAL_SCALE
  n = safeNormalize(n * vec3(u_normalScale, u_normalScale, 1.0), vec3(0.0, 0.0, 1.0)); //@shader.lab.normal-scale
#endif
#ifdef TOKSVIG
  //@shader.lab.kept-length
  //@shader.lab.kept-length
  //@shader.lab.kept-length
#if defined(SAMPLE_LEVEL0)
  float keptStored = textureLod(tex_normalLength, v_uv, 0.0).r;
#elif defined(FORCE_LEVEL)
  float keptStored = textureLod(tex_normalLength, v_uv, u_level).r;
#elif defined(LOD_BIAS)
  float keptStored = texture(tex_normalLength, v_uv, u_lodBias).r;
#else
  float keptStored = texture(tex_normalLength, v_uv).r;
#endif
  float keptLength = 1.0 - keptStored * keptStored; //@shader.lab.kept-length-decode
#endif
#endif

#ifdef NORMAL_MAP
  mat3 TBN = mat3(T, B, N);      //@shader.lab.tbn-columns
#ifdef NO_NORMALIZE
  N = TBN * n; //@shader.lab.no-normalize
#else
  N = safeNormalize(TBN * n, N);
#endif
#endif

#ifdef DEBUG_VIEW
  //@shader.lab.debug-view
  //@shader.lab.debug-view
  //@shader.lab.debug-view
  //@shader.lab.debug-view
#if defined(DEBUG_UV)
  vec3 value = vec3(v_uv, 0.0);
  vec3 shown = value;                                    //@shader.lab.debug-uv
#elif defined(DEBUG_TANGENT_W)
  vec3 value = vec3(v_bitangentSign, 0.0, 0.0);
  vec3 shown = value.x < 0.0 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0); //@shader.lab.debug-w
#elif defined(DEBUG_N_DOT_L)
  vec3 value = vec3(dot(N, u_lightDirection), 0.0, 0.0); //@shader.lab.debug-n-dot-l
  vec3 shown = vec3(max(value.x, 0.0));
#else
#if defined(DEBUG_GEOMETRY_NORMAL)
  vec3 value = geometryNormal;
#elif defined(DEBUG_TANGENT)
  vec3 value = T;
#elif defined(DEBUG_BITANGENT)
  vec3 value = B;                                        //@shader.lab.debug-bitangent
#elif defined(DEBUG_TEXEL)
  vec3 value = n;                                        //@shader.lab.debug-texel
#elif defined(DEBUG_SHADING_NORMAL)
  vec3 value = N;                                        //@shader.lab.debug-shading
#endif
  vec3 shown = value * 0.5 + 0.5;
#endif
#ifdef FLOAT_TARGET
  fragColor = vec4(value, 1.0);                          //@shader.lab.debug-float
#else
  fragColor = vec4(shown, 1.0);                          //@shader.lab.debug-levels
#endif
#else

#ifdef DIFFUSE
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
#ifdef SPECULAR
  //@shader.lab.blinn-phong
  //@shader.lab.blinn-phong
  //@shader.lab.blinn-phong
  //@shader.lab.blinn-phong
  vec3 V = safeNormalize(u_cameraPosition - v_worldPosition, N);
  vec3 H = safeNormalize(u_lightDirection + V, N);
  float shininess = u_shininess;
#ifdef TOKSVIG
  //@shader.lab.toksvig
  //@shader.lab.toksvig
  //@shader.lab.toksvig
  //@shader.lab.toksvig
  float kept = clamp(keptLength, 1e-4, 1.0);
  shininess *= kept / mix(shininess, 1.0, kept);
#endif
#ifdef GEOMETRIC_AA
  //@shader.lab.geometric-aa
  //@shader.lab.geometric-aa
  //@shader.lab.geometric-aa
  //@shader.lab.geometric-aa
  vec3 dNx = dFdx(N), dNy = dFdy(N);
  float kernel = min(0.5 * (dot(dNx, dNx) + dot(dNy, dNy)), 0.18);
  shininess = 2.0 / min(2.0 / (shininess + 2.0) + kernel, 1.0) - 2.0;
#endif
  float highlight = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), shininess) * (shininess + 8.0) / 8.0 : 0.0;
  colour += vec3(0.35 * highlight);
#endif
#else
  float diffuse = 1.0;
  vec3 colour = albedo;
#endif
#ifdef FLOAT_TARGET
  //@shader.lab.float-target
  fragColor = vec4(N, diffuse);
#elif defined(LINEAR_OUTPUT)
  fragColor = vec4(colour, 1.0); //@shader.lab.linear-output
#else
  fragColor = vec4(linearToSrgb(colour), 1.0);
#endif
#endif
}

#endif
