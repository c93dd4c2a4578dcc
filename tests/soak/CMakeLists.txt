# Long-running checks: the showcase soak (GLINT_SOAK_FRAMES sets its length) and map-set consistency under a
# concurrent publisher. Both threaded, so scripts/sanitize thread runs them too.
glint_add_test(soak_tests SOURCES soak_test.cpp map_consistency_test.cpp
  LIBS glint_render glint_backends glint_markup glint_scene glint_capture LABELS soak)
