// The typed event: one line of events.jsonl holds the payload's fields beside the diagnostics,
// and a typed kind cannot be made without its payload (the evaluation would read nothing).
#include "estimator/types/event.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace gf {
namespace {

TEST(Event, LineHoldsPayloadDetailTimeAndType) {
  const Event e = Event::of(toNs(2.5), ev::GnssEpoch{9, 7, "none", 7}, {{"speed_mps", 0.8}});
  const nlohmann::json j = e.toJson();
  EXPECT_EQ(j["type"], "gnss_epoch");
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 2.5);
  EXPECT_EQ(j["n_obs"], 9);
  EXPECT_EQ(j["pr_used"], 7);
  EXPECT_EQ(j["gated"], "none");
  EXPECT_DOUBLE_EQ(j["speed_mps"].get<double>(), 0.8);
  // The line reads back into the payload (events.jsonl is the program's edge).
  EXPECT_EQ(j.get<ev::GnssEpoch>().n_used, 7);
}

TEST(Event, PayloadOnlyForItsKind) {
  const Event e = Event::of(toNs(1.0), ev::Initialized{"visual", 0.7});
  ASSERT_NE(e.as<ev::Initialized>(), nullptr);
  EXPECT_EQ(e.as<ev::Initialized>()->mode, "visual");
  EXPECT_EQ(e.as<ev::Solver>(), nullptr);
  const Event plain{toNs(1.0), "keyframe", {{"parallax_px", 12.0}}};
  EXPECT_EQ(plain.as<ev::Initialized>(), nullptr);
  EXPECT_EQ(plain.toJson()["parallax_px"], 12.0);
}

TEST(Event, TypedKindWithoutPayloadIsRefused) {
  for (const char* kind : {"initialized", "solver", "reset", "gnss_epoch", "gnss_satellite_rejected"}) {
    EXPECT_TRUE(ev::isTyped(kind)) << kind;
    EXPECT_THROW((Event{toNs(1.0), kind, {{"pr_used", 3}}}), std::logic_error) << kind;
  }
  EXPECT_FALSE(ev::isTyped("stationary_start"));
}

}  // namespace
}  // namespace gf
