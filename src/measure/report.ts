/**
 * What the cost panel shows of a measurement, pure: each choice's figures as text, how the
 * times were taken, and the plot as a data tree. The page hands this module to the panel
 * (ui/cost-results.ts) when it first shows results; `npm run bench` writes the same text and plot.
 */
export { costText, harnessLines, plotText, pointOf } from './cost-text';
export { costPlot, FONT, paretoFront } from './plot';
export { variantLabel } from './variants';
