// hough_avx2: run-time-dispatched AVX2 part of the kernel (being written).
