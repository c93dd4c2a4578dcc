# Environment capture sources (docs/capture.md); targets are added as their sources land.
