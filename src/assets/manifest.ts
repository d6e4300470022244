/** The files `npm run assets` makes, under public/assets/, and the lesson loads. */
export const ASSETS = {
  /** The wavy normal map, lossless: the source every compressed variant is measured against. */
  normalSource: 'wavy-normal.png',
  /** Stone tiles, sRGB. */
  colour: 'stone-color.png',
  /** The normal map as BC1/DXT1, RGB, full mip chain. */
  normalBC1: 'wavy-bc1.dds',
  /** The Z-stripped normal map (blue zeroed before encoding) as BC1, full mip chain. */
  normalBC1XY: 'wavy-bc1-xy.dds',
} as const;
