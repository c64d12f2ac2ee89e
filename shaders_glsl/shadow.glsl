// Set 2's shadow block: the shadow views, read by phong.vert's depth pass (which view: the draw's
// gl_InstanceIndex) and by phong.frag's lookups.
layout(std140, set = SET_SHADOW, binding = BINDING_SHADOW) uniform ShadowUbo { ShadowBlock shadow; };
// phong.vert as the depth pass of a shadow map: only the position, in the shadow view.
layout(constant_id = SPEC_SHADOW_PASS) const bool SHADOW_PASS = false;
