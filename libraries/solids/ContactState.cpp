#include "solids/ContactState.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "solids/DictionaryLookup.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gcsph::solids {

using detail::number;
using detail::scoped;
using detail::whereOf;

namespace {

core::DictionaryItem finite(double v, const std::string& what)
{
  if (!std::isfinite(v))
    throw core::Error("cannot write the contact state: " + what + " is not finite (" + number(v) + ")");
  return core::DictionaryItem::makeNumber(v);
}

std::vector<core::DictionaryItem> vectorItems(const Eigen::Vector3d& v, const std::string& what)
{
  return {core::DictionaryItem::makeList({finite(v.x(), what), finite(v.y(), what), finite(v.z(), what)})};
}

// (The parser refuses non-finite numbers: what get returns is finite.)
Eigen::Vector3d readVector(const core::Dictionary& d, const std::string& key)
{
  const auto a = d.get<std::array<double, 3>>(key);
  return {a[0], a[1], a[2]};
}

constexpr const char* loadKeys[] = {"force", "moment", "previousForce", "previousMoment"};

} // namespace

std::filesystem::path contactStatePath(const std::filesystem::path& timeDir)
{
  return timeDir / "contacts";
}

void writeContactState(const std::filesystem::path& file, const DemScene& scene, const DemState& state,
                       std::string_view timeName)
{
  const std::size_t n = scene.bodies.size();
  if (state.contact.size() != n || state.previousContact.size() != n)
    throw core::Error("cannot write the contact state: it has loads of " + std::to_string(state.contact.size()) +
                      " bodies for the scene's " + std::to_string(n));
  core::Dictionary out;
  detail::addFoamHeader(out, "contacts", timeName);
  out.setItems("previousSubstep", {finite(state.previousSubstep, "the previous sub-step")});
  core::Dictionary& loads = out.addSubDict("loads");
  for (std::size_t b = 0; b < n; ++b) {
    const std::string& name = scene.bodies[b].name;
    core::Dictionary& d = loads.addSubDict(name);
    const Eigen::Vector3d* v[] = {&state.contact[b].force, &state.contact[b].moment, &state.previousContact[b].force,
                                  &state.previousContact[b].moment};
    for (int k = 0; k < 4; ++k)
      d.setItems(loadKeys[k], vectorItems(*v[k], "body '" + name + "' " + loadKeys[k]));
  }
  core::Dictionary& springs = out.addSubDict("springs");
  for (std::size_t k = 0; k < state.history.size(); ++k) {
    const ContactHistoryEntry& e = state.history[k];
    const ContactKey& key = e.key;
    const bool wall = key.first < 0;
    if (key.second < 0 || static_cast<std::size_t>(key.second) >= n ||
        (wall ? static_cast<std::size_t>(-1 - key.first) >= scene.walls.size()
              : static_cast<std::size_t>(key.first) >= n))
      throw core::Error("cannot write the contact state: spring " + std::to_string(k) +
                        " names a body or wall the scene does not have");
    core::Dictionary& d = springs.addSubDict("spring" + std::to_string(k));
    if (wall)
      d.set<std::string>("wall", scene.walls[static_cast<std::size_t>(-1 - key.first)].name);
    else
      d.set<std::string>("first", scene.bodies[static_cast<std::size_t>(key.first)].name);
    d.set<std::string>("second", scene.bodies[static_cast<std::size_t>(key.second)].name);
    d.setItems("features", {core::DictionaryItem::makeList({core::DictionaryItem::makeNumber(key.featureA),
                                                            core::DictionaryItem::makeNumber(key.featureB)})});
    d.setItems("spring", vectorItems(e.spring, "spring " + std::to_string(k)));
    if (e.rolling != Eigen::Vector3d::Zero())
      d.setItems("rolling", vectorItems(e.rolling, "rolling spring " + std::to_string(k)));
  }
  out.write(file);
}

void readContactState(const std::filesystem::path& file, const DemScene& scene, DemState& state)
{
  if (!std::filesystem::is_regular_file(file))
    throw core::Error("cannot read the contact state " + file.string() + ": no such file");
  const core::Dictionary dict = core::Dictionary::read(file);
  dict.checkKeys({"previousSubstep", "loads", "springs"});
  const std::size_t n = scene.bodies.size();
  const double previous = dict.get<double>("previousSubstep");
  if (!(previous >= 0.0))
    throw core::FatalIOError(whereOf(dict, "previousSubstep"),
                             "contact state: previousSubstep must be zero or positive, got " + number(previous),
                             "previousSubstep");

  const core::Dictionary& loads = dict.subDict("loads");
  const std::vector<std::string> names = loads.keys();
  std::vector<DemLoad> now(n), before(n);
  for (std::size_t b = 0; b < std::max(n, names.size()); ++b) {
    if (b >= names.size())
      throw core::FatalIOError(loads.where(), "contact state: no loads of body '" + scene.bodies[b].name + "'",
                               "loads");
    if (b >= n || names[b] != scene.bodies[b].name)
      throw core::FatalIOError(loads.findEntry(names[b])->where,
                               "contact state: body '" + names[b] + "' where the case's body " + std::to_string(b) +
                                   (b < n ? " is '" + scene.bodies[b].name + "'" : std::string(" does not exist")) +
                                   " (the bodies of <time>/solids, in order)",
                               scoped(loads, names[b]));
    const core::Dictionary& d = loads.subDict(names[b]);
    d.checkKeys({loadKeys[0], loadKeys[1], loadKeys[2], loadKeys[3]});
    now[b] = {readVector(d, "force"), readVector(d, "moment")};
    before[b] = {readVector(d, "previousForce"), readVector(d, "previousMoment")};
  }

  const auto bodyIndex = [&](const core::Dictionary& d, const std::string& key) {
    const std::string name = d.get<std::string>(key);
    for (std::size_t b = 0; b < n; ++b)
      if (scene.bodies[b].name == name)
        return static_cast<int>(b);
    throw core::FatalIOError(whereOf(d, key), "contact state: the case has no body '" + name + "'", scoped(d, key));
  };
  ContactHistory history;
  const core::Dictionary& springs = dict.subDict("springs");
  for (const std::string& s : springs.keys()) {
    const core::Dictionary& d = springs.subDict(s);
    d.checkKeys({"first", "wall", "second", "features", "spring", "rolling"});
    ContactHistoryEntry e;
    if (d.found("first") == d.found("wall"))
      throw core::FatalIOError(d.where(), "contact state: spring '" + s + "' needs one of `first` (a body) or `wall`",
                               scoped(springs, s));
    if (d.found("wall")) {
      const std::string wall = d.get<std::string>("wall");
      const auto it = std::find_if(scene.walls.begin(), scene.walls.end(),
                                   [&](const ContactWall& w) { return w.name == wall; });
      if (it == scene.walls.end())
        throw core::FatalIOError(whereOf(d, "wall"), "contact state: the case has no contact wall '" + wall + "'",
                                 scoped(d, "wall"));
      e.key.first = -1 - static_cast<int>(it - scene.walls.begin());
    } else {
      e.key.first = bodyIndex(d, "first");
    }
    e.key.second = bodyIndex(d, "second");
    const auto features = d.get<std::vector<double>>("features");
    if (features.size() != 2 || features[0] != std::floor(features[0]) || features[1] != std::floor(features[1]) ||
        std::abs(features[0]) > 1e9 || std::abs(features[1]) > 1e9)
      throw core::FatalIOError(whereOf(d, "features"), "contact state: features must be two integers (a b)",
                               scoped(d, "features"));
    e.key.featureA = static_cast<int>(features[0]);
    e.key.featureB = static_cast<int>(features[1]);
    e.spring = readVector(d, "spring");
    if (d.found("rolling"))
      e.rolling = readVector(d, "rolling");
    for (const ContactHistoryEntry& other : history)
      if (other.key == e.key)
        throw core::FatalIOError(d.where(), "contact state: spring '" + s + "' is of a contact already given",
                                 scoped(springs, s));
    history.push_back(e);
  }
  std::sort(history.begin(), history.end(),
            [](const ContactHistoryEntry& a, const ContactHistoryEntry& b) { return a.key < b.key; });
  state.contact = std::move(now);
  state.previousContact = std::move(before);
  state.previousSubstep = previous;
  state.history = std::move(history);
  state.contacts.clear();
}

bool restoreContactState(const std::filesystem::path& timeDir, const DemScene& scene, DemState& state)
{
  const std::filesystem::path file = contactStatePath(timeDir);
  if (!std::filesystem::exists(file))
    return false;
  readContactState(file, scene, state);
  return true;
}

} // namespace gcsph::solids
