// The tumorvis._tumorvis extension: Logic's Python face (see python/tumorvis/__init__.py).
#include "Bindings.h"

#include "Core/Error.h"
#include "Core/ErrorText.h"

#include <new>

namespace tv::python {

py::array_t<double> toNumpy(const glm::dvec3& v) {
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_at(i) = v[i];
  return a;
}

py::array_t<double> toNumpy(const glm::dmat3& m) {
  py::array_t<double> a({3, 3});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.mutable_at(r, c) = m[c][r];
  return a;
}

glm::dvec3 toVec3(const py::handle& sequence, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(sequence);
  if (!a || a.size() != 3) throw py::value_error(std::string(what) + ": expected 3 numbers");
  return glm::dvec3(a.at(0), a.at(1), a.at(2));
}

glm::dmat3 toMat3(const py::handle& matrix, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(matrix);
  if (!a || a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3) throw py::value_error(std::string(what) + ": expected a 3x3 matrix");
  glm::dmat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = a.at(r, c);
  return m;
}

py::object fromJsonText(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

} // namespace tv::python

PYBIND11_MODULE(_tumorvis, m) {
  namespace py = pybind11;
  using namespace tv::python;
  m.doc() = "Tumorvis Logic in Python (wrapped, not re-implemented): volumes, studies, the tumor index, "
            "registration, rendering and the TumorComparison module.";

  // tumorvis.Error: every error of Tumorvis; InputError: bad input (the CLI's exit 2), with the
  // CLI's one-line message "SUBJECT: PROBLEM"; InternalError: a bug or a library failure (exit 1);
  // Cancelled: the work was cancelled through a progress reporter.
  static py::exception<tv::InputError> error(m, "Error", PyExc_Exception);
  static py::object inputError = py::reinterpret_steal<py::object>(
      PyErr_NewException("tumorvis.InputError", error.ptr(), nullptr));
  static py::object internalError = py::reinterpret_steal<py::object>(
      PyErr_NewException("tumorvis.InternalError", error.ptr(), nullptr));
  static py::object cancelled = py::reinterpret_steal<py::object>(
      PyErr_NewException("tumorvis.Cancelled", error.ptr(), nullptr));
  m.attr("InputError") = inputError;
  m.attr("InternalError") = internalError;
  m.attr("Cancelled") = cancelled;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::builtin_exception&) {
      throw; // pybind11's own (TypeError, ValueError ...)
    } catch (const tv::InputError& e) {
      PyErr_SetString(inputError.ptr(), tv::userMessage(e.what()).c_str());
    } catch (const tv::Cancelled&) {
      PyErr_SetString(cancelled.ptr(), "cancelled");
    } catch (const std::bad_alloc&) {
      PyErr_SetString(internalError.ptr(), "out of memory");
    } catch (const std::exception& e) {
      PyErr_SetString(internalError.ptr(), tv::userMessage(e.what()).c_str());
    }
  });

  bindVolumes(m);
  bindStudies(m);
  bindRendering(m);
  bindComparison(m);
}
