/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* Checks the C API through pkg-config: a bad configuration gives NULL and a message,
 * never an abort; a good one gives a participant with the right mesh dimensions. */
#include <couplet/couplet.h>

#include <stdio.h>
#include <string.h>

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: c-adapter CONFIG\n");
    return 2;
  }
  couplet_participant *bad = couplet_create("SolverOne", "/nonexistent/config.xml", 0, 1);
  if (bad != NULL || strlen(couplet_last_error()) == 0) {
    fprintf(stderr, "expected an error for a missing configuration\n");
    return 1;
  }
  printf("missing configuration reported: %.80s...\n", couplet_last_error());
  couplet_participant *p = couplet_create("SolverOne", argv[1], 0, 1);
  if (p == NULL) {
    fprintf(stderr, "create failed: %s\n", couplet_last_error());
    return 1;
  }
  const int dim = couplet_get_mesh_dimensions(p, "SolverOne-Mesh");
  const int wrong = couplet_get_mesh_dimensions(p, "SolverOne-Mesch");
  printf("dimensions %d; wrong mesh name gives %d: %s\n", dim, wrong, couplet_last_error());
  /* The restart extension: a negative start time is refused with a message, a valid one taken. */
  const int negative = couplet_set_start_time(p, -1.0);
  const int restart = strstr(couplet_last_error(), "restart time") != NULL;
  const int valid = couplet_set_start_time(p, 0.5);
  printf("set_start_time(-1) gives %d, set_start_time(0.5) gives %d\n", negative, valid);
  couplet_destroy(p);
  printf("couplet %s C API ok\n", couplet_version());
  return (dim == 3 && wrong == -1 && negative == -1 && restart && valid == 0) ? 0 : 1;
}
