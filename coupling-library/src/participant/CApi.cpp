// SPDX-License-Identifier: LGPL-3.0-or-later
// The C API: each call runs the C++ API and turns a couplet::Error into -1 plus a
// thread-local message, so no exception crosses the C boundary.
#include <couplet/Participant.hpp>
#include <couplet/couplet.h>

#include <string>

struct couplet_participant {
  couplet::Participant participant;
};

namespace {

thread_local std::string lastError;

template <class F> int call(F &&f) {
  try {
    lastError.clear();
    return f();
  } catch (const std::exception &e) {
    lastError = e.what();
    return -1;
  }
}

} // namespace

extern "C" {

couplet_participant *couplet_create(const char *name, const char *config, int rank, int size) {
  couplet_participant *result = nullptr;
  call([&] {
    result = new couplet_participant{couplet::Participant(name ? name : "", config ? config : "", rank, size)};
    return 0;
  });
  return result;
}

void couplet_destroy(couplet_participant *p) { delete p; }
const char *couplet_last_error(void) { return lastError.c_str(); }
const char *couplet_version(void) { return couplet::versionInformation(); }

int couplet_set_start_time(couplet_participant *p, double time) {
  return call([&] { p->participant.setStartTime(time); return 0; });
}
int couplet_initialize(couplet_participant *p) { return call([&] { p->participant.initialize(); return 0; }); }
int couplet_advance(couplet_participant *p, double dt) { return call([&] { p->participant.advance(dt); return 0; }); }
int couplet_finalize(couplet_participant *p) { return call([&] { p->participant.finalize(); return 0; }); }

int couplet_is_coupling_ongoing(const couplet_participant *p) {
  return call([&] { return p->participant.isCouplingOngoing() ? 1 : 0; });
}
int couplet_is_time_window_complete(const couplet_participant *p) {
  return call([&] { return p->participant.isTimeWindowComplete() ? 1 : 0; });
}
double couplet_get_max_time_step_size(const couplet_participant *p) {
  double dt = -1.0;
  call([&] { dt = p->participant.getMaxTimeStepSize(); return 0; });
  return dt;
}
int couplet_requires_initial_data(couplet_participant *p) {
  return call([&] { return p->participant.requiresInitialData() ? 1 : 0; });
}
int couplet_requires_writing_checkpoint(couplet_participant *p) {
  return call([&] { return p->participant.requiresWritingCheckpoint() ? 1 : 0; });
}
int couplet_requires_reading_checkpoint(couplet_participant *p) {
  return call([&] { return p->participant.requiresReadingCheckpoint() ? 1 : 0; });
}
int couplet_get_mesh_dimensions(const couplet_participant *p, const char *mesh) {
  return call([&] { return p->participant.getMeshDimensions(mesh); });
}
int couplet_get_data_dimensions(const couplet_participant *p, const char *mesh, const char *data) {
  return call([&] { return p->participant.getDataDimensions(mesh, data); });
}
int couplet_get_mesh_vertex_size(const couplet_participant *p, const char *mesh) {
  return call([&] { return p->participant.getMeshVertexSize(mesh); });
}
int couplet_set_mesh_vertices(couplet_participant *p, const char *mesh, int count, const double *coordinates,
                              int *ids) {
  return call([&] {
    const int dim = p->participant.getMeshDimensions(mesh);
    p->participant.setMeshVertices(mesh, {coordinates, static_cast<std::size_t>(count) * dim},
                                   {ids, static_cast<std::size_t>(count)});
    return 0;
  });
}
int couplet_set_mesh_edges(couplet_participant *p, const char *mesh, int count, const int *ids) {
  return call([&] { p->participant.setMeshEdges(mesh, {ids, static_cast<std::size_t>(count) * 2}); return 0; });
}
int couplet_set_mesh_triangles(couplet_participant *p, const char *mesh, int count, const int *ids) {
  return call([&] { p->participant.setMeshTriangles(mesh, {ids, static_cast<std::size_t>(count) * 3}); return 0; });
}
int couplet_set_mesh_quads(couplet_participant *p, const char *mesh, int count, const int *ids) {
  return call([&] { p->participant.setMeshQuads(mesh, {ids, static_cast<std::size_t>(count) * 4}); return 0; });
}
int couplet_set_mesh_tetrahedra(couplet_participant *p, const char *mesh, int count, const int *ids) {
  return call([&] { p->participant.setMeshTetrahedra(mesh, {ids, static_cast<std::size_t>(count) * 4}); return 0; });
}
int couplet_write_data(couplet_participant *p, const char *mesh, const char *data, int count, const int *ids,
                       const double *values) {
  return call([&] {
    const std::size_t n = static_cast<std::size_t>(count);
    const std::size_t dim = static_cast<std::size_t>(p->participant.getDataDimensions(mesh, data));
    p->participant.writeData(mesh, data, {ids, n}, {values, n * dim});
    return 0;
  });
}
int couplet_read_data(const couplet_participant *p, const char *mesh, const char *data, int count, const int *ids,
                      double relativeReadTime, double *values) {
  return call([&] {
    const std::size_t n = static_cast<std::size_t>(count);
    const std::size_t dim = static_cast<std::size_t>(p->participant.getDataDimensions(mesh, data));
    p->participant.readData(mesh, data, {ids, n}, relativeReadTime, {values, n * dim});
    return 0;
  });
}

} // extern "C"
