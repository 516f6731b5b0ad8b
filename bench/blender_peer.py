"""The Blender peer of bench/video.py (issue 38): Debian 12's Blender 3.4.1
imports a BVH file, parents a UV sphere to each joint and a cylinder to each
bone of the armature, and renders every STEP-th frame with the Workbench
engine to H.264 at 800x600, as the issue measured it. Blender's BVH importer
opens the file with mode 'rU', which Python 3.11 refuses: this script copies
the importer, patches 'rU' to 'r' in the copy and imports with that.
    blender -b --factory-startup --python-exit-code 1 -P bench/blender_peer.py -- \
        FILE.bvh OUT.mp4 STEP [LAST_FRAME]
Prints one JSON line: the import and render seconds and the frames rendered."""
import json
import os
import shutil
import sys
import tempfile
import time

import bpy
import io_anim_bvh
from bpy_extras.io_utils import axis_conversion
from mathutils import Matrix, Vector

args = sys.argv[sys.argv.index("--") + 1:]
bvh, out, step = args[0], os.path.abspath(args[1]), int(args[2])
last = int(args[3]) if len(args) > 3 else None

# The importer, patched in a copy.
patched = tempfile.mkdtemp()
shutil.copytree(os.path.dirname(io_anim_bvh.__file__), os.path.join(patched, "bvh_patched"))
source = os.path.join(patched, "bvh_patched", "import_bvh.py")
with open(source) as f:
    text = f.read()
with open(source, "w") as f:
    f.write(text.replace("'rU'", "'r'"))
sys.path.insert(0, patched)
from bvh_patched import import_bvh  # noqa: E402

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
start = time.perf_counter()
# As the File > Import > BVH operator calls it: Y up, -Z forward, unit scale.
import_bvh.load(bpy.context, bvh, global_matrix=axis_conversion(from_forward="-Z",
                                                                from_up="Y").to_4x4(),
                frame_start=1, update_scene_duration=True, report=print)
imported = time.perf_counter() - start
armature = next(o for o in scene.objects if o.type == "ARMATURE")

# A sphere per joint (at each bone's head and each leaf's tail) and a
# cylinder per bone, parented to the bones, made at the rest pose.
scene.frame_set(1)
heads = [armature.matrix_world @ b.head for b in armature.pose.bones]  # Framed on frame 1.
armature.data.pose_position = "REST"
bpy.context.view_layer.update()
low = Vector([min(h[i] for h in heads) for i in range(3)])
high = Vector([max(h[i] for h in heads) for i in range(3)])
centre, size = (low + high) / 2, max(high - low)


def parent_to(obj, bone):
    """Parents `obj` to `bone` of the armature, keeping where it is now."""
    world = obj.matrix_world.copy()
    obj.parent = armature
    obj.parent_type = "BONE"
    obj.parent_bone = bone.name
    pose_bone = armature.pose.bones[bone.name]
    tail = armature.matrix_world @ pose_bone.matrix @ Matrix.Translation((0, bone.length, 0))
    obj.matrix_parent_inverse = tail.inverted()
    obj.matrix_world = world


for bone in armature.data.bones:
    head = armature.matrix_world @ bone.head_local
    tail = armature.matrix_world @ bone.tail_local
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.02 * size, location=head, segments=16, ring_count=8)
    parent_to(bpy.context.object, bone)
    if not bone.children:
        bpy.ops.mesh.primitive_uv_sphere_add(radius=0.02 * size, location=tail, segments=16, ring_count=8)
        parent_to(bpy.context.object, bone)
    length = (tail - head).length
    if length > 1e-6:
        direction = (tail - head).normalized()
        bpy.ops.mesh.primitive_cylinder_add(radius=0.01 * size, depth=length, vertices=12)
        cylinder = bpy.context.object
        turn = Vector((0, 0, 1)).rotation_difference(direction).to_matrix().to_4x4()
        cylinder.matrix_world = Matrix.Translation((head + tail) / 2) @ turn
        parent_to(cylinder, bone)
armature.data.pose_position = "POSE"

# A camera that sees the walk, a Workbench render to H.264.
# Looking along +y at the figure's rest box, far enough for the walk.
bpy.ops.object.camera_add(location=centre + Vector((0, -4 * size, 0)),
                          rotation=(1.5708, 0, 0))
scene.camera = bpy.context.object
scene.render.engine = "BLENDER_WORKBENCH"
scene.render.resolution_x, scene.render.resolution_y = 800, 600
scene.render.resolution_percentage = 100
scene.frame_step = step
if last is not None:
    scene.frame_end = last
scene.render.image_settings.file_format = "FFMPEG"
scene.render.ffmpeg.format = "MPEG4"
scene.render.ffmpeg.codec = "H264"
scene.render.filepath = out
start = time.perf_counter()
bpy.ops.render.render(animation=True)
rendered = time.perf_counter() - start
frames = len(range(scene.frame_start, scene.frame_end + 1, step))
print(json.dumps({"import_seconds": imported, "render_seconds": rendered, "frames": frames}))
