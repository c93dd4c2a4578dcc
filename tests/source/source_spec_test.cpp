// Every form of environment source string and every way to get one wrong, parsed by the one parser: the value it
// gives (written out by `describe`) or the exact message.
#include "source/source_spec.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace glint {
namespace {

// "KIND [TARGET|...] {KEY=VALUE, ...}", and for faults "faults plan=PLAN (INNER)".
std::string describe(const SourceSpec& spec) {
    std::string text(sourceKindName(spec.kind));
    if (spec.kind == SourceKind::Faults) return text + " plan=" + spec.faultPlan + " (" + describe(*spec.inner) + ")";
    text += " [";
    for (std::size_t i = 0; i < spec.targets.size(); ++i) text += (i ? "|" : "") + spec.targets[i];
    text += "] {";
    for (std::size_t i = 0; i < spec.options.size(); ++i) {
        text += (i ? ", " : "") + spec.options[i].first + "=" + spec.options[i].second;
    }
    return text + "}";
}

struct Form {
    std::string text;
    std::string value;      // describe() of the parsed value
    std::string formatted;  // format(): the text again, empty and overridden options dropped
    std::string rig;        // describe() of rig(): the camera source under the fault plans
};

const std::vector<Form> kForms = {
    {"default", "built-in [default] {}", "default", "built-in [default] {}"},
    {"area-light", "built-in [area-light] {}", "area-light", "built-in [area-light] {}"},
    {"probes/studio.hdr", "image [probes/studio.hdr] {}", "probes/studio.hdr", "image [probes/studio.hdr] {}"},
    // Anything that is not a built-in or a camera kind names an image, ':' and '?' included.
    {"default?size=8x8", "image [default?size=8x8] {}", "default?size=8x8", "image [default?size=8x8] {}"},
    {"virtual", "image [virtual] {}", "virtual", "image [virtual] {}"},
    {"libcameras", "image [libcameras] {}", "libcameras", "image [libcameras] {}"},
    {"http://host/probe.hdr", "image [http://host/probe.hdr] {}", "http://host/probe.hdr", "image [http://host/probe.hdr] {}"},
    {"virtual:p.hdr", "virtual [p.hdr] {}", "virtual:p.hdr", "virtual [p.hdr] {}"},
    {"virtual:p.hdr?size=64x48&path=turn", "virtual [p.hdr] {size=64x48, path=turn}", "virtual:p.hdr?size=64x48&path=turn",
     "virtual [p.hdr] {size=64x48, path=turn}"},
    // One probe: a comma is part of its name. The last '?' starts the options.
    {"virtual:a,b.hdr", "virtual [a,b.hdr] {}", "virtual:a,b.hdr", "virtual [a,b.hdr] {}"},
    {"virtual:what?.hdr?map=64", "virtual [what?.hdr] {map=64}", "virtual:what?.hdr?map=64", "virtual [what?.hdr] {map=64}"},
    {"virtual:p.hdr?&size=64x48&&map=128&", "virtual [p.hdr] {size=64x48, map=128}", "virtual:p.hdr?size=64x48&map=128",
     "virtual [p.hdr] {size=64x48, map=128}"},
    // A key given again overrides the earlier value (a test rig's string extended with a bigger map, say).
    {"virtual:p.hdr?map=64&size=8x8&map=128", "virtual [p.hdr] {map=128, size=8x8}", "virtual:p.hdr?map=128&size=8x8",
     "virtual [p.hdr] {map=128, size=8x8}"},
    {"virtual:p.hdr?profile=gamma:2.2&fill=", "virtual [p.hdr] {profile=gamma:2.2, fill=}", "virtual:p.hdr?profile=gamma:2.2&fill=",
     "virtual [p.hdr] {profile=gamma:2.2, fill=}"},
    {"frames:recorded/set?loop=0", "frames [recorded/set] {loop=0}", "frames:recorded/set?loop=0", "frames [recorded/set] {loop=0}"},
    {"video:front.avi", "video [front.avi] {}", "video:front.avi", "video [front.avi] {}"},
    {"video:front.avi,back.avi?exposure=0.5", "video [front.avi|back.avi] {exposure=0.5}",
     "video:front.avi,back.avi?exposure=0.5", "video [front.avi|back.avi] {exposure=0.5}"},
    {"v4l2:/dev/video0,/dev/video1?bracket=2&settle=3", "v4l2 [/dev/video0|/dev/video1] {bracket=2, settle=3}",
     "v4l2:/dev/video0,/dev/video1?bracket=2&settle=3", "v4l2 [/dev/video0|/dev/video1] {bracket=2, settle=3}"},
    {"libcamera", "libcamera [] {}", "libcamera", "libcamera [] {}"},
    {"libcamera:", "libcamera [] {}", "libcamera", "libcamera [] {}"},
    {"libcamera?size=640x480&timeout=3000", "libcamera [] {size=640x480, timeout=3000}", "libcamera?size=640x480&timeout=3000",
     "libcamera [] {size=640x480, timeout=3000}"},
    {"libcamera:cam0,cam1?gain=2", "libcamera [cam0|cam1] {gain=2}", "libcamera:cam0,cam1?gain=2", "libcamera [cam0|cam1] {gain=2}"},
    {"faults:disconnect@3x2+stall@6:500ms|virtual:p.hdr?map=64",
     "faults plan=disconnect@3x2+stall@6:500ms (virtual [p.hdr] {map=64})",
     "faults:disconnect@3x2+stall@6:500ms|virtual:p.hdr?map=64", "virtual [p.hdr] {map=64}"},
    {"faults:nan@1|faults:stall@2|frames:set", "faults plan=nan@1 (faults plan=stall@2 (frames [set] {}))",
     "faults:nan@1|faults:stall@2|frames:set", "frames [set] {}"},
};

TEST(SourceSpec, EveryFormParsesIntoItsValue) {
    for (const Form& form : kForms) {
        const Result<SourceSpec> parsed = parseSourceSpec(form.text);
        ASSERT_TRUE(parsed.ok()) << form.text << ": " << parsed.error();
        const SourceSpec& spec = parsed.value();
        EXPECT_EQ(spec.text, form.text);
        EXPECT_EQ(describe(spec), form.value) << form.text;
        EXPECT_EQ(spec.format(), form.formatted) << form.text;
        EXPECT_EQ(describe(spec.rig()), form.rig) << form.text;
        EXPECT_EQ(spec.camera(), spec.kind != SourceKind::BuiltIn && spec.kind != SourceKind::Image) << form.text;
        // What format() writes parses back into the same value.
        const Result<SourceSpec> again = parseSourceSpec(spec.format());
        ASSERT_TRUE(again.ok()) << form.text << ": " << again.error();
        EXPECT_EQ(describe(again.value()), form.value) << form.text;
    }
}

struct Malformed {
    std::string text;
    std::string error;
};

const std::vector<Malformed> kMalformed = {
    {"", "empty environment source (use 'default', an image path or a camera source)"},
    {"virtual:", "source 'virtual:': expected virtual:PROBE.hdr"},
    {"virtual:?size=64x48", "source 'virtual:?size=64x48': expected virtual:PROBE.hdr"},
    {"frames:", "source 'frames:': expected frames:DIR"},
    {"video:", "source 'video:': expected video:FRONT[,BACK]"},
    {"video:a.avi,", "source 'video:a.avi,': expected video:FRONT[,BACK]"},
    {"video:a.avi,b.avi,c.avi", "source 'video:a.avi,b.avi,c.avi': expected video:FRONT[,BACK]"},
    {"v4l2:,/dev/video1", "source 'v4l2:,/dev/video1': expected v4l2:/dev/videoN[,/dev/videoM]"},
    {"libcamera:a,b,c", "source 'libcamera:a,b,c': expected libcamera[:FRONT_ID[,BACK_ID]]"},
    {"libcamera:,b", "source 'libcamera:,b': expected libcamera[:FRONT_ID[,BACK_ID]]"},
    {"virtual:p.hdr?size", "source 'virtual:p.hdr?size': option 'size' is not KEY=VALUE"},
    {"virtual:p.hdr?size=64x48&=5", "source 'virtual:p.hdr?size=64x48&=5': option '=5' is not KEY=VALUE"},
    {"virtual:p.hdr?sise=10x10",
     "source 'virtual:p.hdr?sise=10x10': unknown option 'sise' (virtual takes back-exposures, back-fov, bracket, exposure, "
     "fill, front-fov, highlights, interval, map, noise, path, profile, rate, response, seed, size, stops, supersample, "
     "time, well)"},
    {"frames:set?seed=1", "source 'frames:set?seed=1': unknown option 'seed' (frames takes fill, highlights, loop, map, profile)"},
    {"video:a.avi?gain=2",
     "source 'video:a.avi?gain=2': unknown option 'gain' (video takes back-fov, bracket, exposure, fill, front-fov, "
     "highlights, map, profile, settle, stops)"},
    {"v4l2:/dev/video0?timeout=5",
     "source 'v4l2:/dev/video0?timeout=5': unknown option 'timeout' (v4l2 takes back-fov, bracket, exposure, fill, "
     "front-fov, highlights, map, profile, settle, stops)"},
    {"libcamera?settle=1",
     "source 'libcamera?settle=1': unknown option 'settle' (libcamera takes back-fov, bracket, exposure, fill, front-fov, "
     "gain, highlights, map, profile, size, stops, timeout)"},
    {"faults:disconnect@3", "source 'faults:disconnect@3': expected faults:PLAN|SOURCE"},
    {"faults:|virtual:p.hdr", "source 'faults:|virtual:p.hdr': expected faults:PLAN|SOURCE"},
    {"faults:nan@1|default", "source 'faults:nan@1|default': faults wrap a camera source, not 'default'"},
    {"faults:nan@1|", "empty environment source (use 'default', an image path or a camera source)"},
    {"faults:nan@1|virtual:", "source 'virtual:': expected virtual:PROBE.hdr"},
};

TEST(SourceSpec, EveryMalformedFormIsOneExactError) {
    for (const Malformed& form : kMalformed) {
        const Result<SourceSpec> parsed = parseSourceSpec(form.text);
        ASSERT_FALSE(parsed.ok()) << form.text << " parsed as " << describe(parsed.value());
        EXPECT_EQ(parsed.error(), form.error) << form.text;
    }
}

// The typed readers that the camera sources read their options through; their messages name the source too.
TEST(SourceSpec, TypedOptionsReadTheirValueOrSayWhyNot) {
    const SourceSpec spec = parseSourceSpec("virtual:p.hdr?bracket=3&stops=1.5&size=64x48&seed=x&noise=inf&well=-1&map=96x").value();
    EXPECT_EQ(spec.option("bracket"), "3");
    EXPECT_EQ(spec.option("rate"), std::nullopt);
    EXPECT_EQ(spec.intOption("bracket", 2, 1, 8).value(), 3);
    EXPECT_EQ(spec.intOption("supersample", 2, 1, 4).value(), 2);
    EXPECT_EQ(spec.doubleOption("stops", 4.0, 0.0, 16.0).value(), 1.5);
    EXPECT_EQ(spec.sizeOption("size", {160, 120}).value(), std::make_pair(64, 48));
    EXPECT_EQ(spec.sizeOption("time", {160, 120}).value(), std::make_pair(160, 120));

    const std::string source = "source '" + spec.text + "': ";
    EXPECT_EQ(spec.intOption("bracket", 2, 1, 2).error(), source + "bracket=3 is not an integer in 1..2");
    EXPECT_EQ(spec.intOption("seed", 1, 0, 100).error(), source + "seed=x is not an integer in 0..100");
    EXPECT_EQ(spec.doubleOption("noise", 0.0, 0.0, 0.5).error(), source + "noise=inf is not a number in 0.000000..0.500000");
    EXPECT_EQ(spec.doubleOption("well", 0.0, 0.0, 1e9).error(), source + "well=-1 is not a number in 0.000000..1000000000.000000");
    EXPECT_EQ(spec.sizeOption("stops", {8, 8}).error(), source + "stops=1.5 is not WxH");
    EXPECT_EQ(spec.sizeOption("map", {8, 8}).error(), source + "map=96x is not WxH with sides in 8..8192");
    EXPECT_EQ(spec.sizeOption("bracket", {8, 8}).error(), source + "bracket=3 is not WxH");
}

}  // namespace
}  // namespace glint
