/** Types of csp.mjs: the Content Security Policy, as a meta tag's text and as a header's. */
export const CSP_META: string;
export const CSP_HEADER: string;
