// hough: the AHCC pipeline kernel (being written).
