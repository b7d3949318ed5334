// The colour of the nearest member of a big union without carrying colours through its fold:
// each member's distance keeps its index in its lowest mantissa bits (MEMBER_INDEX_MASK), so
// the fold is one min a member, and the index of the least picks the colour once. Distances
// within 2^-(23 - bits) of each other may pick the one of lower index (their surfaces touch).
// A distance is finite here: an infinity's bits with an index in them would read as NaN, and
// the index of a NaN, still masked, names a member's colour all the same.
float packMember(float d, uint index) {
  return uintBitsToFloat((floatBitsToUint(d) & ~MEMBER_INDEX_MASK) | index);
}

uint memberIndex(float packed) {
  return floatBitsToUint(packed) & MEMBER_INDEX_MASK;
}
