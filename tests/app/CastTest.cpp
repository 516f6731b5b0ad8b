// The window's cast of characters: adding, removing and selecting, one
// scene clock over clips of mixed rates and offsets, picking among figures
// and "name:joint".
#include "app/Cast.h"

#include <sstream>

#include "TestUtil.h"

using skel::app::Cast;
using skel::app::Session;

namespace {

Session opened(const std::string& path) {
    Session s;
    EXPECT_TRUE(s.openSkeleton(path)) << s.message();
    return s;
}

// A two-joint clip whose root x is the frame's index: `frames` frames,
// `frameTime` apart.
std::string clipFile(const std::string& name, int frames, double frameTime) {
    std::ostringstream bvh;
    bvh << "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n"
        << " CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        << " JOINT Spine\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
        << "  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: " << frames
        << "\nFrame Time: " << frameTime << "\n";
    for (int f = 0; f < frames; ++f) {
        bvh << f << " 0 0 0 0 0 0 0 0\n";
    }
    return skeltest::writeTmp(name, bvh.str());
}

float rootX(const Session& s) {
    return s.model().jointMatList[0][3].x;
}

}  // namespace

TEST(Cast, AddsRemovesAndSelectsCharacters) {
    Cast cast(opened(skeltest::dataPath("human.skel")));
    EXPECT_FALSE(cast.several());
    EXPECT_FALSE(cast.remove(0));  // The last one stays.
    cast.add(opened(skeltest::dataPath("snake.skel")));
    cast.add(opened(skeltest::dataPath("human.skel")));
    ASSERT_EQ(cast.size(), 3u);
    EXPECT_EQ(cast.selected(), 2u);  // The one added.
    EXPECT_EQ(cast.character(0).name, "human");
    EXPECT_EQ(cast.character(1).name, "snake");
    EXPECT_EQ(cast.character(2).name, "human-2");
    EXPECT_EQ(cast.character(0).colour, skel::kFirstCharacterColour);
    EXPECT_EQ(cast.character(1).colour, skel::characterColour(1));
    cast.select(7);  // Out of range: ignored.
    EXPECT_EQ(cast.selected(), 2u);
    cast.select(1);
    EXPECT_EQ(&cast.selectedSession(), &cast.session(1));
    // Removing one before the selection keeps the same character selected.
    ASSERT_TRUE(cast.remove(0));
    EXPECT_EQ(cast.selected(), 0u);
    EXPECT_EQ(cast.character(0).name, "snake");
    EXPECT_EQ(cast.selectedSession().model().jointCount(), 40u);
    // Removing the selected last one selects the one before.
    cast.select(1);
    ASSERT_TRUE(cast.remove(1));
    EXPECT_EQ(cast.selected(), 0u);
    EXPECT_FALSE(cast.several());
    // A session that opens another model gives its character a new name.
    ASSERT_TRUE(cast.selectedSession().openSkeleton(skeltest::dataPath("hand.skel")));
    cast.sync();
    EXPECT_EQ(cast.character(0).name, "hand");
    EXPECT_EQ(cast.unpickable(0).size(), cast.session(0).model().jointCount());
}

TEST(Cast, OneCharacterPlaysOnItsOwnPlayer) {
    Cast cast(opened(clipFile("alone.bvh", 11, 0.1)));
    EXPECT_EQ(&cast.clock(), &cast.session(0).player());
    cast.clock().play();
    cast.tick(0.25);
    EXPECT_NEAR(cast.session(0).player().time(), 0.25, 1e-12);
    EXPECT_NEAR(rootX(cast.session(0)), 2.5f, 1e-5f);
}

TEST(Cast, SceneTimeIsEachCharactersLocalTime) {
    // 1 s at 10 fps, and 2 s at 4 fps starting 0.5 s into the scene.
    Cast cast(opened(clipFile("ten.bvh", 11, 0.1)));
    cast.add(opened(clipFile("four.bvh", 9, 0.25)));
    cast.character(1).timeOffset = 0.5;
    cast.retime();
    // The scene's clock: 2.5 s at the first clip's frame time.
    EXPECT_EQ(cast.clock().frames(), 26);
    EXPECT_DOUBLE_EQ(cast.clock().frameTime(), 0.1);
    cast.clock().seek(12);  // 1.2 s: the first holds its last frame.
    cast.sync();
    EXPECT_EQ(cast.session(0).player().frame(), 10);
    EXPECT_EQ(cast.session(1).player().frame(), 3);  // 0.7 s is nearest frame 3 (0.75 s).
    EXPECT_FLOAT_EQ(rootX(cast.session(0)), 10.0f);
    EXPECT_FLOAT_EQ(rootX(cast.session(1)), 3.0f);
    cast.clock().seek(2);  // 0.2 s: the second holds its first frame.
    cast.sync();
    EXPECT_EQ(cast.session(0).player().frame(), 2);
    EXPECT_EQ(cast.session(1).player().frame(), 0);
    // Playing, each shows its clip between frames at t - its offset.
    cast.clock().seek(6);
    cast.clock().play();
    cast.tick(0.4);  // t = 1.0 s
    EXPECT_TRUE(cast.session(1).player().playing());
    EXPECT_NEAR(cast.session(1).player().time(), 0.5, 1e-9);
    EXPECT_NEAR(rootX(cast.session(1)), 2.0f, 1e-4f);
    cast.tick(0.05);  // t = 1.05 s
    EXPECT_NEAR(rootX(cast.session(1)), 0.55f / 0.25f, 1e-4f);
    EXPECT_NEAR(rootX(cast.session(0)), 10.0f, 1e-4f);
    EXPECT_DOUBLE_EQ(cast.localTime(1), skel::Scene::localTime(cast.character(1), 1.05));
}

// A recording's frames: every character at its local time of any moment,
// between frames too, in its scene matrices; the clock stays where it is and
// the next sync() shows its moment again.
TEST(Cast, ShowTimeShowsEveryCharacterAtAnyMomentAndLeavesTheClock) {
    Cast cast(opened(clipFile("ten.bvh", 11, 0.1)));
    cast.add(opened(clipFile("four.bvh", 9, 0.25)));
    cast.character(1).timeOffset = 0.5;
    cast.retime();
    cast.clock().seek(3);
    cast.sync();
    for (const double t : {0.0, 0.37, 1.05, 2.5}) {
        cast.showTime(t);
        for (std::size_t i = 0; i < 2; ++i) {
            const double local = skel::Scene::localTime(cast.character(i), t);
            const float frame = static_cast<float>(local / cast.session(i).player().frameTime());
            EXPECT_NEAR(rootX(cast.session(i)), frame, 1e-4f) << "character " << i << " at " << t;
            const skel::Character& c = cast.character(i);
            EXPECT_NEAR(c.joints[0][3].x, c.scale * frame + c.placement.x, 1e-4f);
        }
        EXPECT_EQ(cast.clock().frame(), 3);
    }
    cast.sync();
    EXPECT_FLOAT_EQ(rootX(cast.session(0)), 3.0f);
    EXPECT_FLOAT_EQ(rootX(cast.session(1)), 0.0f);  // 0.3 s: before its clip, at its first frame.
}

TEST(Cast, AnEditWhilePlayingPausesTheSceneOnThatFrame) {
    Cast cast(opened(clipFile("ten.bvh", 11, 0.1)));
    cast.add(opened(clipFile("four.bvh", 9, 0.25)));  // Selected.
    cast.character(1).timeOffset = 0.5;
    cast.retime();
    cast.clock().play();
    cast.tick(1.05);  // Its local time 0.55 s: nearest frame 2.
    ASSERT_TRUE(cast.selectedSession().setJoint(1, {10, 0, 0}));
    cast.sync();
    EXPECT_FALSE(cast.clock().playing());
    EXPECT_EQ(cast.session(1).player().frame(), 2);
    EXPECT_NEAR(cast.clock().time(), 0.5 + 0.5, 1e-9);
    cast.sync();  // And it stays there.
    EXPECT_EQ(cast.session(1).player().frame(), 2);
    EXPECT_FALSE(cast.session(0).player().playing());
    EXPECT_TRUE(cast.session(1).unsaved());
    EXPECT_FALSE(cast.session(0).unsaved());
}

TEST(Cast, RemovingDownToOneHandsTheClockBack) {
    Cast cast(opened(clipFile("ten.bvh", 11, 0.1)));
    cast.add(opened(clipFile("four.bvh", 9, 0.25)));
    cast.clock().setSpeed(2.0f);
    cast.clock().seek(4);
    cast.sync();
    ASSERT_TRUE(cast.remove(0));
    EXPECT_EQ(&cast.clock(), &cast.session(0).player());
    EXPECT_FLOAT_EQ(cast.clock().speed(), 2.0f);
    EXPECT_EQ(cast.clock().frame(), 2);  // 0.4 s of its 4 fps clip: frame 1.6, nearest 2.
}

TEST(Cast, PicksTheCharacterUnderTheCursor) {
    Cast cast(opened(skeltest::dataPath("human.skel")));
    cast.add(opened(skeltest::dataPath("human.skel")));
    cast.add(opened(skeltest::dataPath("snake.skel")));
    cast.arrange(skel::SceneLayout::kRow, 1);
    skel::app::PickInput view;
    view.framebufferSize = {1600.0f, 600.0f};
    view.view.zoom = 0.4f;
    view.fit.matrix = glm::translate(glm::mat4(1.0f), glm::vec3(-1.0f, 0.0f, 0.0f));
    // Every pickable joint of every figure is picked as a joint of its own.
    int tested = 0;
    for (std::size_t c = 0; c < cast.size(); ++c) {
        skel::app::PickInput in = view;
        in.fit.matrix = view.fit.matrix * cast.placementMatrix(c);
        const auto& joints = cast.session(c).model().jointMatList;
        for (std::size_t j = 0; j < joints.size(); ++j) {
            if (cast.unpickable(c)[j]) {
                continue;
            }
            const glm::vec3 at = skel::app::projectToScreen(in, glm::vec3(joints[j][3]));
            const Cast::Hit hit = cast.pick(view, glm::vec2(at));
            EXPECT_EQ(hit.character, static_cast<int>(c)) << "joint " << j;
            ++tested;
        }
    }
    EXPECT_GT(tested, 50);
    // Nothing far from every figure; a hidden figure is never picked.
    EXPECT_EQ(cast.pick(view, {1.0f, 1.0f}).character, -1);
    cast.character(1).visible = false;
    skel::app::PickInput in = view;
    in.fit.matrix = view.fit.matrix * cast.placementMatrix(1);
    const glm::vec3 at =
        skel::app::projectToScreen(in, glm::vec3(cast.session(1).model().jointMatList[0][3]));
    EXPECT_NE(cast.pick(view, glm::vec2(at)).character, 1);
}

TEST(Cast, QualifiedJointsNameACharacter) {
    Cast cast(opened(clipFile("walk.bvh", 2, 0.1)));
    cast.add(opened(clipFile("walk.bvh", 2, 0.1)));
    cast.add(opened(clipFile("take:1.bvh", 2, 0.1)));
    ASSERT_EQ(cast.character(1).name, "walk-2");
    using Ref = std::optional<std::pair<std::size_t, std::string_view>>;
    EXPECT_EQ(cast.qualifiedJoint("walk-2:Spine"), (Ref{{1, "Spine"}}));
    EXPECT_EQ(cast.qualifiedJoint("walk:3"), (Ref{{0, "3"}}));
    EXPECT_EQ(cast.qualifiedJoint("take:1:Hips"), (Ref{{2, "Hips"}}));
    EXPECT_EQ(cast.qualifiedJoint("mixamorig:Hips"), std::nullopt);  // A joint's own name.
    EXPECT_EQ(cast.qualifiedJoint("walk:"), std::nullopt);
    EXPECT_EQ(cast.qualifiedJoint(":Hips"), std::nullopt);
    EXPECT_EQ(cast.qualifiedJoint("Hips"), std::nullopt);
    EXPECT_EQ(cast.named("walk-2"), std::optional<std::size_t>(1));
    EXPECT_EQ(cast.named("run"), std::nullopt);
}

TEST(Cast, LoadsCountOpensAddsAndRemovesButNotSelecting) {
    Cast cast(opened(clipFile("ten.bvh", 11, 0.1)));
    std::uint64_t last = cast.loads();
    const auto grew = [&] {
        const bool more = cast.loads() > last;
        last = cast.loads();
        return more;
    };
    cast.add(opened(clipFile("four.bvh", 9, 0.25)));
    EXPECT_TRUE(grew());
    cast.select(0);
    cast.sync();
    EXPECT_FALSE(grew());
    // The selected one opens another clip: a new name, and the scene's
    // clock spans the longer clip.
    ASSERT_TRUE(cast.selectedSession().openSkeleton(clipFile("long.bvh", 41, 0.1)));
    cast.sync();
    EXPECT_TRUE(grew());
    EXPECT_EQ(cast.character(0).name, "long");
    EXPECT_EQ(cast.clock().frames(), 41);
    EXPECT_TRUE(cast.remove(1));
    EXPECT_TRUE(grew());
    // A session's own failure changes nothing.
    EXPECT_FALSE(cast.selectedSession().openSkeleton(skeltest::tmpPath("missing.bvh")));
    cast.sync();
    EXPECT_FALSE(grew());
}

// Pictures of other moments pose the scene's copies: they follow every
// edit, and the box is measured again once the edit ends.
TEST(Cast, TheScenesCopiesFollowEditsAndAreMeasuredWhenTheyEnd) {
    Cast cast(opened(clipFile("ten.bvh", 11, 0.1)));
    cast.add(opened(clipFile("four.bvh", 9, 0.25)));  // Selected.
    const skel::Bounds before = cast.scene().clipBox(1);
    Session& s = cast.selectedSession();
    s.beginEdit();
    s.editJoint(1, {0, 0, 90});  // The spine lies along -x at frame 0.
    cast.sync();
    const skel::Clip& copy = cast.pictureScene()[1].model.clip();
    ASSERT_EQ(copy.frameCount, s.model().clip().frameCount);
    for (std::size_t k = 0; k < copy.values.size(); ++k) {
        ASSERT_EQ(copy.values[k], s.model().clip().values[k]) << k;
    }
    EXPECT_EQ(cast.scene().clipBox(1).min, before.min) << "measured while the edit goes on";
    s.endEdit();
    cast.sync();
    EXPECT_LT(cast.scene().clipBox(1).min.x, before.min.x - 0.5f);
    // Posing the copy moves the scene's matrices; showSessions puts the
    // session's pose back.
    const glm::mat4 shown = cast.scene()[1].joints[2];
    cast.pictureScene().setTime(1.0);
    cast.showSessions();
    EXPECT_EQ(cast.scene()[1].joints[2], shown);
}
