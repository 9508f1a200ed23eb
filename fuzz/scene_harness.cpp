#include "scene_harness.hpp"

#include <exception>
#include <typeinfo>

#include "exitflow/scene.hpp"

namespace exitflow::fuzz {

Input split_input(const std::string& bytes) {
  Input in;
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= bytes.size()) {
    const size_t end = bytes.find('\n', start);
    if (end == std::string::npos) {
      if (start < bytes.size()) lines.push_back(bytes.substr(start));  // no line after a final newline
      break;
    }
    lines.push_back(bytes.substr(start, end - start));
    start = end + 1;
  }
  bool in_sets = false;
  for (const auto& line : lines) {
    if (!in_sets && line == "--set") {
      in_sets = true;
    } else if (in_sets) {
      in.sets.push_back(line);
    } else {
      in.scene += line + "\n";
    }
  }
  return in;
}

namespace {

Outcome finding(const std::string& what) { return {Verdict::finding, what}; }

// Runs `parse` and turns what it throws into an outcome; `resolved` gets to_yaml of the result.
template <class Parse>
Outcome guarded(const std::string& stage, Parse parse, std::string& resolved) {
  try {
    resolved = to_yaml(parse());
    return {Verdict::accepted, ""};
  } catch (const SceneError& e) {
    return {Verdict::rejected, e.what()};
  } catch (const std::exception& e) {
    // main.cpp reports these too, but as exit code 1 ("anything else"), not as a bad scene naming a key.
    return finding(stage + " threw " + typeid(e).name() + ": " + e.what());
  } catch (...) {
    return finding(stage + " threw something that is not a std::exception");
  }
}

}  // namespace

Outcome check_scene_input(const std::string& bytes) {
  const Input in = split_input(bytes);
  std::string resolved;
  const Outcome first = guarded("parse_scene", [&] { return parse_scene(in.scene, "fuzz.yaml", in.sets); }, resolved);
  if (first.verdict != Verdict::accepted) return first;

  // Silently wrong values show up here: the resolved scene (what `exitflow show` prints and a run
  // records) must read back to itself, and applying the --set strings to it again must change nothing
  // (they won the first time).
  std::string again;
  const Outcome reread = guarded("parse_scene(to_yaml(p))", [&] { return parse_scene(resolved, "resolved.yaml"); }, again);
  if (reread.verdict != Verdict::accepted)
    return finding("the resolved scene does not read back: " + reread.what + "\nresolved scene:\n" + resolved);
  if (again != resolved) return finding("the resolved scene reads back different:\n" + resolved + "---- read back:\n" + again);
  if (!in.sets.empty()) {
    const Outcome reset =
        guarded("parse_scene(to_yaml(p), sets)", [&] { return parse_scene(resolved, "resolved.yaml", in.sets); }, again);
    if (reset.verdict != Verdict::accepted)
      return finding("the --set strings are refused on the resolved scene: " + reset.what + "\nresolved scene:\n" + resolved);
    if (again != resolved)
      return finding("the --set strings did not win (applying them again changes the scene):\n" + resolved +
                     "---- with the --set strings again:\n" + again);
    // A --set string changes its key only: applied to the file or to the file's resolved scene (every
    // key written out once, no anchors) it gives the same scene. Only where the file alone is accepted.
    std::string file_alone, on_resolved;
    if (guarded("parse_scene(file)", [&] { return parse_scene(in.scene, "fuzz.yaml"); }, file_alone).verdict ==
            Verdict::accepted &&
        guarded("parse_scene(to_yaml(file), sets)", [&] { return parse_scene(file_alone, "resolved.yaml", in.sets); },
                on_resolved).verdict == Verdict::accepted &&
        on_resolved != resolved)
      return finding("the --set strings change more than their keys:\n" + resolved +
                     "---- the same --set strings on the file's resolved scene:\n" + on_resolved);
  }
  return first;
}

}  // namespace exitflow::fuzz
