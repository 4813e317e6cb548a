// hough_avx2: no vector kernel. The voting is a scatter (one increment per radius step along a
// ray), which AVX2 cannot do without a conflict-free gather/scatter; the edge stage is OpenCV's
// own dispatched code. Kept as the place for one, should profiling ever call for it.
