// The fragment stage of both depth passes (shadow_depth.frag, shadow_distance.frag): alpha-masked
// casters drop what the lit pass drops, so their shadows have the same holes.
void discard_masked_texels() {
    if (ALPHA_MASK) {
        float alpha = texture(diffuse_map, slot_uv(SLOT_DIFFUSE)).a * material.diffuse_factor.a * in_color.a;
        if (alpha < material.alpha_cutoff)
            discard;
    }
}
