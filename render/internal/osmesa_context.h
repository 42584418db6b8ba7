// One OSMesa GL core context and the tiny window-system buffer it is bound to. All rendering goes to
// framebuffer objects, so that buffer only has to exist.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace simloc::render::internal {

class OsmesaContext {
 public:
  // Throws std::runtime_error when no 3.3+ core profile context can be created. `threads` sets
  // LP_NUM_THREADS unless the environment already has it (Mesa reads it once per process).
  explicit OsmesaContext(int threads);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void MakeCurrent();
  // nullptr when the function is unknown.
  void* ProcAddress(const char* name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simloc::render::internal
