/* SPDX-License-Identifier: LGPL-3.0-or-later */
#ifndef COUPLET_COUPLET_H
#define COUPLET_COUPLET_H
/* C API of Couplet, for C and Fortran (iso_c_binding) adapters. It mirrors
 * couplet::Participant. Functions returning int return 0 on success (or the queried
 * value, >= 0) and -1 on error; couplet_last_error() then gives the message.
 * Nothing here aborts the process. */
#ifdef __cplusplus
#include <couplet/Export.hpp>
#else
#define COUPLET_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef struct couplet_participant couplet_participant;

/* Returns NULL on error (see couplet_last_error()). */
COUPLET_API couplet_participant *couplet_create(const char *participant_name, const char *configuration_file,
                                                int rank, int size);
/* Finalizes if needed and frees the participant. */
COUPLET_API void couplet_destroy(couplet_participant *participant);
/* The message of the last failed call of this thread, or "" if none. */
COUPLET_API const char *couplet_last_error(void);
COUPLET_API const char *couplet_version(void);

/* Couplet extension: continue a restarted run at `time` (Participant::setStartTime), before
   couplet_initialize(). */
COUPLET_API int couplet_set_start_time(couplet_participant *participant, double time);
COUPLET_API int couplet_initialize(couplet_participant *participant);
COUPLET_API int couplet_advance(couplet_participant *participant, double computed_time_step_size);
COUPLET_API int couplet_finalize(couplet_participant *participant);

COUPLET_API int couplet_is_coupling_ongoing(const couplet_participant *participant);
COUPLET_API int couplet_is_time_window_complete(const couplet_participant *participant);
/* Returns a negative value on error. */
COUPLET_API double couplet_get_max_time_step_size(const couplet_participant *participant);
COUPLET_API int couplet_requires_initial_data(couplet_participant *participant);
COUPLET_API int couplet_requires_writing_checkpoint(couplet_participant *participant);
COUPLET_API int couplet_requires_reading_checkpoint(couplet_participant *participant);

COUPLET_API int couplet_get_mesh_dimensions(const couplet_participant *participant, const char *mesh);
COUPLET_API int couplet_get_data_dimensions(const couplet_participant *participant, const char *mesh,
                                            const char *data);
COUPLET_API int couplet_get_mesh_vertex_size(const couplet_participant *participant, const char *mesh);
/* coordinates: count x dimensions values; ids: room for count ids. */
COUPLET_API int couplet_set_mesh_vertices(couplet_participant *participant, const char *mesh, int count,
                                          const double *coordinates, int *ids);
COUPLET_API int couplet_set_mesh_edges(couplet_participant *participant, const char *mesh, int count, const int *ids);
COUPLET_API int couplet_set_mesh_triangles(couplet_participant *participant, const char *mesh, int count,
                                           const int *ids);
COUPLET_API int couplet_set_mesh_quads(couplet_participant *participant, const char *mesh, int count, const int *ids);
COUPLET_API int couplet_set_mesh_tetrahedra(couplet_participant *participant, const char *mesh, int count,
                                            const int *ids);
/* values: count x data dimensions values. */
COUPLET_API int couplet_write_data(couplet_participant *participant, const char *mesh, const char *data, int count,
                                   const int *ids, const double *values);
COUPLET_API int couplet_read_data(const couplet_participant *participant, const char *mesh, const char *data,
                                  int count, const int *ids, double relative_read_time, double *values);

#ifdef __cplusplus
}
#endif
#endif
