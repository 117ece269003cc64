"""kmfbench first: it sets MKL's reproducibility mode before torch's first computation."""

import kmfbench  # noqa: F401
