// `import tilth`: the public C++ API (include/tilth) for Python (docs/api.md). The bed's
// arrays are NumPy views of the engine's memory (read-only, no copy); stepping releases the
// GIL; tilth's errors arrive as tilth.InputError / NumericalError / OutputError with the
// program's messages and locations.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <span>
#include <string>

#include "tilth/tilth.h"

namespace py = pybind11;

namespace {

PyObject* g_error = nullptr;            // tilth.Error, the base of the three
PyObject* g_input_error = nullptr;      // also a ValueError
PyObject* g_numerical_error = nullptr;  // also an ArithmeticError
PyObject* g_output_error = nullptr;     // also an OSError

PyObject* new_error(py::module_& m, const char* name, PyObject* base, const char* doc) {
  py::tuple bases = base ? py::make_tuple(py::handle(g_error), py::handle(base))
                         : py::make_tuple(py::handle(PyExc_RuntimeError));
  const std::string full = std::string("tilth.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

// Raises `type` with the message and the given attributes set on the exception.
void raise(PyObject* type, const char* what, const py::dict& attributes) {
  py::object exc = py::reinterpret_borrow<py::object>(type)(what);
  for (auto [key, value] : attributes) py::setattr(exc, key, value);
  PyErr_SetObject(type, exc.ptr());
}

// A read-only NumPy view of `data` whose base is `owner` (the Simulation: kept alive while
// the view is).
template <class T>
py::array view(std::span<const T> data, const py::object& owner) {
  if (data.empty()) return py::array_t<T>(py::ssize_t(0));
  py::array a(py::dtype::of<T>(), {static_cast<py::ssize_t>(data.size())},
              {static_cast<py::ssize_t>(sizeof(T))}, data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// sim.bed and sim.machine: handles that keep their Simulation alive.
struct PyBed {
  py::object sim;
  tilth::Bed bed() const { return sim.cast<const tilth::Simulation&>().bed(); }
};
struct PyMachine {
  py::object sim;
  tilth::Machine machine() const { return sim.cast<const tilth::Simulation&>().machine(); }
};

// How often (in steps) a Python signal (Ctrl-C) is looked for while stepping.
constexpr int kSignalCheckEvery = 64;

std::string text_of(const py::handle& value) { return py::str(value).cast<std::string>(); }

tilth::Settings settings_of(const py::object& set) {
  tilth::Settings out;
  if (set.is_none()) return out;
  for (auto [key, value] : set.cast<py::dict>()) out.emplace_back(text_of(key), text_of(value));
  return out;
}

std::array<double, 3> triple(const py::object& v) {
  const auto s = v.cast<std::vector<double>>();
  if (s.size() != 3) throw py::value_error("expected three numbers (x, y, z)");
  return {s[0], s[1], s[2]};
}

}  // namespace

PYBIND11_MODULE(tilth, m) {
  m.doc() = "tilth: agricultural implements in soil, straw and additives (Bullet + DEM)";
  m.attr("__version__") = tilth::version();

  g_error = new_error(m, "Error", nullptr, "Base of tilth's errors.");
  g_input_error = new_error(m, "InputError", PyExc_ValueError,
                            "Bad input: .file, .line, .column (0 when unknown), .message.");
  g_numerical_error = new_error(m, "NumericalError", PyExc_ArithmeticError,
                                "A run that went numerically wrong: .time (s), the diagnosis.");
  g_output_error =
      new_error(m, "OutputError", PyExc_OSError, "An output that cannot be written: .path.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tilth::InputError& e) {
      py::dict a;
      a["file"] = e.where().file;
      a["line"] = e.where().line;
      a["column"] = e.where().column;
      a["message"] = e.message();
      raise(g_input_error, e.what(), a);
    } catch (const tilth::NumericalError& e) {
      py::dict a;
      a["time"] = e.time();
      raise(g_numerical_error, e.what(), a);
    } catch (const tilth::OutputError& e) {
      py::dict a;
      a["path"] = e.path();
      raise(g_output_error, e.what(), a);
    }
  });

  py::class_<tilth::JointReading>(m, "Joint")
      .def_readonly("name", &tilth::JointReading::name)
      .def_readonly("position", &tilth::JointReading::position, "rad or m")
      .def_readonly("velocity", &tilth::JointReading::velocity, "rad/s or m/s")
      .def_readonly("torque", &tilth::JointReading::torque,
                    "N*m or N applied by the joint's drive over the last machine step")
      .def_readonly("driven", &tilth::JointReading::driven)
      .def("__repr__", [](const tilth::JointReading& j) {
        return "<tilth.Joint " + j.name + " position=" + std::to_string(j.position) +
               " velocity=" + std::to_string(j.velocity) + " torque=" + std::to_string(j.torque) +
               ">";
      });

  py::class_<PyMachine>(m, "Machine")
      .def_property_readonly("joint_names",
                             [](const PyMachine& pm) { return pm.machine().joint_names(); })
      .def("joint", [](const PyMachine& pm, const std::string& n) { return pm.machine().joint(n); })
      .def_property_readonly(
          "draft", [](const PyMachine& pm) { return pm.machine().draft(); },
          "N, the hitch's force along travel")
      .def_property_readonly("vertical_force",
                             [](const PyMachine& pm) { return pm.machine().vertical_force(); })
      .def_property_readonly("hitch_position",
                             [](const PyMachine& pm) { return pm.machine().hitch_position(); })
      .def("link_position",
           [](const PyMachine& pm, const std::string& l) { return pm.machine().link_position(l); })
      .def("link_rotation",
           [](const PyMachine& pm, const std::string& l) { return pm.machine().link_rotation(l); });

  py::class_<PyBed>(m, "Bed",
                    "The particle arrays as read-only NumPy views of the engine's memory, valid "
                    "until the next advance() or add_source(); the engine re-orders particles, "
                    "so follow one by its id.")
      .def("__len__", [](const PyBed& b) { return b.bed().size(); })
      .def_property_readonly("x", [](const PyBed& b) { return view(b.bed().x(), b.sim); })
      .def_property_readonly("y", [](const PyBed& b) { return view(b.bed().y(), b.sim); })
      .def_property_readonly("z", [](const PyBed& b) { return view(b.bed().z(), b.sim); })
      .def_property_readonly("vx", [](const PyBed& b) { return view(b.bed().vx(), b.sim); })
      .def_property_readonly("vy", [](const PyBed& b) { return view(b.bed().vy(), b.sim); })
      .def_property_readonly("vz", [](const PyBed& b) { return view(b.bed().vz(), b.sim); })
      .def_property_readonly(
          "positions",
          [](const PyBed& b) {
            const tilth::Bed bed = b.bed();
            return py::make_tuple(view(bed.x(), b.sim), view(bed.y(), b.sim), view(bed.z(), b.sim));
          },
          "(x, y, z): the engine holds each coordinate in its own array")
      .def_property_readonly("velocities",
                             [](const PyBed& b) {
                               const tilth::Bed bed = b.bed();
                               return py::make_tuple(view(bed.vx(), b.sim), view(bed.vy(), b.sim),
                                                     view(bed.vz(), b.sim));
                             })
      .def_property_readonly("radius", [](const PyBed& b) { return view(b.bed().radius(), b.sim); })
      .def_property_readonly("mass", [](const PyBed& b) { return view(b.bed().mass(), b.sim); })
      .def_property_readonly("material",
                             [](const PyBed& b) { return view(b.bed().material(), b.sim); })
      .def_property_readonly("id", [](const PyBed& b) { return view(b.bed().id(), b.sim); })
      .def_property_readonly("liquid", [](const PyBed& b) { return view(b.bed().liquid(), b.sim); })
      .def_property_readonly("removed", [](const PyBed& b) { return b.bed().removed(); })
      .def("bond_counts", [](const PyBed& b) {
        const std::vector<int> c = b.bed().bond_counts();
        return py::array_t<int>(static_cast<py::ssize_t>(c.size()), c.data());
      });

  py::class_<tilth::Simulation>(m, "Simulation")
      .def(
          "advance",
          [](tilth::Simulation& s, double until) {
            // Ctrl-C while stepping: the run stops at the end of the coupling interval (its
            // outputs valid, as tilth run on SIGINT) and KeyboardInterrupt is raised.
            struct Watch {
              tilth::Simulation& sim;
              bool keyboard = false;
              int counter = 0;
              ~Watch() { sim.set_stop_check({}); }
            } watch{s};
            s.set_stop_check([&watch]() -> std::string {
              if (watch.keyboard) return "stopped by SIGINT";
              if (++watch.counter % kSignalCheckEvery != 0) return "";
              py::gil_scoped_acquire gil;
              if (PyErr_CheckSignals() == 0) return "";
              PyErr_Clear();
              watch.keyboard = true;
              return "stopped by SIGINT";
            });
            {
              py::gil_scoped_release release;
              s.advance(until);
            }
            if (watch.keyboard) {
              PyErr_SetNone(PyExc_KeyboardInterrupt);
              throw py::error_already_set();
            }
          },
          py::arg("until"), "Steps until the simulated time reaches `until` (s, absolute).")
      .def_property_readonly("time", &tilth::Simulation::time)
      .def_property_readonly("steps", &tilth::Simulation::steps)
      .def_property_readonly("end_time", &tilth::Simulation::end_time)
      .def_property_readonly("interrupted", &tilth::Simulation::interrupted)
      .def_property_readonly("bed",
                             [](py::object self) {
                               self.cast<const tilth::Simulation&>().bed();  // throws without
                               return PyBed{self};
                             })
      .def_property_readonly("machine",
                             [](py::object self) {
                               self.cast<const tilth::Simulation&>().machine();
                               return PyMachine{self};
                             })
      .def("set_drive_speed", &tilth::Simulation::set_drive_speed, py::arg("drive"),
           py::arg("speed"), "rad/s or m/s, from the next step on")
      .def(
          "add_source",
          [](tilth::Simulation& s, const std::string& material, double radius, py::object lo,
             py::object hi, double rate, double mass_rate, py::object velocity, double radius_sd,
             double duration, std::uint64_t seed) {
            tilth::ParticleSource src;
            src.material = material;
            src.radius = radius;
            src.radius_sd = radius_sd;
            src.lo = triple(lo);
            src.hi = triple(hi);
            src.rate = rate;
            src.mass_rate = mass_rate;
            src.velocity = triple(velocity);
            src.duration = duration;
            src.seed = seed;
            s.add_source(src);
          },
          py::arg("material"), py::arg("radius"), py::arg("lo"), py::arg("hi"),
          py::arg("rate") = 0.0, py::arg("mass_rate") = 0.0,
          py::arg("velocity") = py::make_tuple(0.0, 0.0, 0.0), py::arg("radius_sd") = 0.0,
          py::arg("duration") = 0.0, py::arg("seed") = 1)
      .def("summary",
           [](const tilth::Simulation& s) {
             return py::module_::import("json").attr("loads")(s.summary());
           })
      .def("finish", &tilth::Simulation::finish, py::call_guard<py::gil_scoped_release>(),
           "Ends the run: metrics, summary.json; returns its warnings.")
      .def_property_readonly("out", &tilth::Simulation::out)
      .def_property_readonly("last_checkpoint", &tilth::Simulation::last_checkpoint);

  py::class_<tilth::Scene>(m, "Scene")
      .def(py::init([](const std::string& path, py::object set) {
             return tilth::Scene(path, settings_of(set));
           }),
           py::arg("path"), py::arg("set") = py::none(),
           "Loads and checks a scene; `set` as tilth run --set, e.g. {'depth': '50 mm'}.")
      .def_property_readonly("name", &tilth::Scene::name)
      .def_property_readonly("path", &tilth::Scene::path)
      .def_property_readonly("parameters",
                             [](const tilth::Scene& s) {
                               py::dict d;
                               for (const tilth::Parameter& p : s.parameters())
                                 d[py::str(p.name)] = p.value;
                               return d;
                             })
      .def_property_readonly("end_time", &tilth::Scene::end_time)
      .def_property_readonly("time_step", &tilth::Scene::time_step)
      .def_property_readonly("steps", &tilth::Scene::steps)
      .def_property_readonly("joints", &tilth::Scene::joints)
      .def_property_readonly("drives", &tilth::Scene::drives)
      .def_property_readonly("materials", &tilth::Scene::materials)
      .def(
          "prepare_bed",
          [](const tilth::Scene& s, bool force) {
            tilth::BedInfo b;
            {
              py::gil_scoped_release release;
              b = s.prepare_bed(force);
            }
            py::dict d;
            d["particles"] = b.particles;
            d["reused"] = b.reused;
            d["surface"] = b.surface;
            d["bulk_density"] = b.bulk_density;
            d["wall_time"] = b.wall_time;
            d["settled"] = b.settled;
            d["file"] = b.file;
            return d;
          },
          py::arg("force") = false)
      .def(
          "simulation",
          [](const tilth::Scene& s, py::object out, py::object resume) {
            tilth::SimulationOptions o;
            if (!out.is_none()) o.out = text_of(out);
            if (!resume.is_none()) o.resume = text_of(resume);
            // None means no files, with resume too: the run's folder is only read.
            o.files = resume.is_none() || !out.is_none();
            py::gil_scoped_release release;
            return s.simulation(o);
          },
          py::arg("out") = py::none(), py::arg("resume") = py::none(),
          "A simulation at t = 0 (the bed prepared or read); `out`: an output folder as tilth "
          "run --out (None: no files); `resume`: a run's folder to continue from its latest "
          "checkpoint, in that folder when `out` is the same folder, in memory and writing "
          "nothing when `out` is None.");
}
