// field_mask: the AHCC pipeline kernel (being written).
