// No empty-space skipping: every sample of the ray is taken (RAYMARCH_SKIP_EMPTY undefined).
