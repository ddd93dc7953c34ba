# The small scenes whose frames are held fixed (tests/cli/golden_frames.sh) and regenerated on
# purpose only (scripts/update-golden-frames.sh). One case per line: NAME then render arguments;
# every case renders at 320x180 on each backend (tests/data/golden/NAME_cpu.png, NAME_gl.png).
GOLDEN_CASES=(
  "default"
  "default_msaa1 --msaa 1"
  "blueprint_2d --style blueprint --focus 2d:0.3,0.5"
  "pencil_plane --style pencil --focus plane:0,2,0"
  "watercolor_segment --style watercolor --focus segment:*Window*=1,*=0 --msaa 1"
  "coloured_obj @DATA@/coloured.obj --focus 2d:0.5,0.5"
)
