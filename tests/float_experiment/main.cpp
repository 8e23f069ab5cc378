// Float-engine experiment (docs/firmware.md, "Scalar type"): hatches a scene with the engine
// compiled for double (the real one) and for float, writes both marks JSON files.
//   float_experiment SCENE double.json float.json
#include <cstdio>
#include <fstream>

#include "burin/base/atomic_file.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/job.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/marks_io.hpp"
#include "burin/core/scene_io.hpp"
#include "neutral.hpp"

int main(int argc, char** argv) {
  using namespace burin;
  if (argc != 4) return 2;
  const Scene scene = load_scene(argv[1]);
  const std::vector<Mark> host = hatch_scene(scene, {});
  // The job's arrays, decoded, are exactly what the float side needs.
  const std::vector<std::uint8_t> job = pack_job(scene, {});
  JobHeader h;
  if (check_job(job.data(), job.size(), h) != JobStatus::ok) return 1;
  JobShapes shapes(job.data(), h);
  ShapeView v;
  std::vector<Mark> f32;
  int index = 0;
  while (shapes.next(v)) {
    // The job's coded grids decoded to plain doubles, as the float side copies them.
    std::vector<double> width(v.width.size()), spacing(v.spacing.size()), tensors;
    for (std::size_t i = 0; i < width.size(); ++i) {
      width[i] = v.width[i];
      spacing[i] = v.spacing[i];
      const Tensor t = v.direction[i];
      tensors.insert(tensors.end(), {t.xx, t.xy, t.yy});
    }
    NeutralShape n{v.name,
                   v.pen,
                   v.cols,
                   v.rows,
                   int(h.seeding),
                   {v.bbox.x0, v.bbox.y0, v.bbox.x1, v.bbox.y1},
                   v.step,
                   width.data(),
                   spacing.data(),
                   tensors.data(),
                   &v.mask.points->x,
                   &v.barriers.points->x,
                   v.mask.ends,
                   v.barriers.ends,
                   std::uint32_t(v.mask.count),
                   std::uint32_t(v.barriers.count)};
    struct Ctx {
      std::vector<Mark>* out;
      const char* name;
      int index;
    } ctx{&f32, v.name, index};
    const int st = hatch_f32(
        n,
        [](void* c, const f64_t* xyw, std::size_t count) {
          auto* x = static_cast<Ctx*>(c);
          Mark m;
          m.shape = x->name;
          m.shape_index = x->index;
          for (std::size_t i = 0; i < count; ++i)
            m.points.push_back({xyw[3 * i], xyw[3 * i + 1], xyw[3 * i + 2]});
          x->out->push_back(std::move(m));
        },
        &ctx);
    if (st != 0) std::fprintf(stderr, "shape %d: float engine status %d\n", index, st);
    ++index;
  }
  write_file_atomically(argv[2], [&](std::ostream& o) { write_marks_json(o, host); });
  write_file_atomically(argv[3], [&](std::ostream& o) { write_marks_json(o, f32); });
  return 0;
}
