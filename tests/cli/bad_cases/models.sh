# Hostile model files (issue 9): deep nesting, bad indices, header lies, content that is not what
# the extension says, and files a model names outside its folder or that would block. Small
# files are committed under $DATA/bad/models; large, deep or special ones are generated here.
M='$DATA/bad/models'

# Generated: deep node trees, an unterminated PLY header, a binary STL that lies, FIFOs.
{
  printf '{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":['
  awk 'BEGIN { for (i = 0; i < 5000; i++) printf "%s{\"children\":[%d]}", (i ? "," : ""), i + 1; printf ",{}]}" }'
} >"$GEN/deep.gltf"
{
  printf '<?xml version="1.0"?>\n<COLLADA><library_visual_scenes><visual_scene id="s">\n'
  awk 'BEGIN { for (i = 0; i < 5000; i++) printf "<node id=\"n%d\">\n", i; for (i = 0; i < 5000; i++) printf "</node>\n" }'
  printf '</visual_scene></library_visual_scenes></COLLADA>\n'
} >"$GEN/deep.dae"
{
  printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n'
  awk 'BEGIN { for (i = 0; i < 3000; i++) printf "comment padding padding padding\n" }'
} >"$GEN/no_end_header.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' >"$GEN/vertices_2_31.ply"
{ head -c 80 /dev/zero; printf '\x00\x00\x00\x40'; head -c 100 /dev/zero; } >"$GEN/lying.stl"
mkfifo "$GEN/fifo.obj"
mkfifo "$GEN/fifo.png"
printf 'newmtl m\nKd 1 0 0\nmap_Kd fifo.png\n' >"$GEN/fifo_texture.mtl"
printf 'mtllib fifo_texture.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n' >"$GEN/fifo_texture.obj"
mkfifo "$GEN/fifo.bin"
printf '{"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"fifo.bin"}]}\n' >"$GEN/fifo_buffer.gltf"
mkfifo "$GEN/fifo.mtl"
printf 'mtllib fifo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$GEN/fifo_mtllib.obj"

# 1. deep nesting and cycles
bad model_deep_gltf        "nest 257 deep"                 -- render '$GEN/deep.gltf' -o '$OUT/a.png'
bad model_deep_collada     "deep.dae:259: <node> elements nest 257 deep" -- render '$GEN/deep.dae' -o '$OUT/a.png'
bad model_gltf_cycle       "cycle"                         -- render "$M/cycle.gltf" -o '$OUT/a.png'
bad model_gltf_two_parents "child of both node 0 and node 1" -- render "$M/two_parents.gltf" -o '$OUT/a.png'
# 2. bad indices
bad model_off_bad_index    "bad_index.off:9: face 1 names vertex 17, but there are 4 vertices" -- render "$M/bad_index.off" -o '$OUT/a.png'
bad model_off_negative     "negative_index.off:6: face 0 names vertex -1" -- render "$M/negative_index.off" -o '$OUT/a.png'
bad model_ply_bad_index    "bad_index.ply:13: face 0 names vertex 9, but there are 3 vertices" -- render "$M/bad_index.ply" -o '$OUT/a.png'
bad model_ply_negative_bin "face 0 names vertex -5"        -- render "$M/negative_index_binary.ply" -o '$OUT/a.png'
bad model_gltf_bad_index   "names vertex 7, but there are 3 vertices" -- render "$M/bad_index.gltf" -o '$OUT/a.png'
bad model_dae_negative     "negative_index.dae:4: <p> holds the index \"-2147483649\"" -- render "$M/negative_index.dae" -o '$OUT/a.png'
# 3. header lies
bad model_ply_4e9_vertices "declares 4000000000 vertex elements" -- render "$M/huge_vertices.ply" -o '$OUT/a.png'
bad model_ply_2_31         "declares 2147483648 vertex elements" -- render '$GEN/vertices_2_31.ply' -o '$OUT/a.png'
bad model_ply_no_end       "no \"end_header\" line in the first 64 KB" -- render '$GEN/no_end_header.ply' -o '$OUT/a.png'
bad model_off_huge_header  "declares 2147483648 vertices"  -- render "$M/huge_header.off" -o '$OUT/a.png'
bad model_stl_lying        "declaring 1073741824 triangles" -- render '$GEN/lying.stl' -o '$OUT/a.png'
bad model_dae_huge_count   "count=\"4000000000\""          -- render "$M/huge_count.dae" -o '$OUT/a.png'
bad model_glb_lies         "declares 65535 bytes"          -- render "$M/glb_lies.glb" -o '$OUT/a.png'
bad model_gltf_short_buf   "declares 1000000 bytes, but holds only 3" -- render "$M/buffer_short.gltf" -o '$OUT/a.png'
# 4. content vs extension
bad model_ply_as_gltf      "ply_named.gltf: the content is a PLY file, not glTF (rename it .ply)" -- render "$M/ply_named.gltf" -o '$OUT/a.png'
bad model_json_as_ply      "not PLY (rename it .gltf)"     -- render "$M/json_named.ply" -o '$OUT/a.png'
# 5. files a model reaches
bad model_texture_abs      "texture \"/etc/passwd\": an absolute path" -- render "$M/texture_escape.obj" -o '$OUT/a.png'
bad model_mtllib_stdin     "mtllib \"/dev/stdin\""         --within 2 -- render "$M/mtllib_stdin.obj" -o '$OUT/a.png'
bad model_mtllib_escape    "outside the model's folder"    -- render "$M/mtllib_escape.obj" -o '$OUT/a.png'
bad model_buffer_abs       "buffer \"/etc/passwd\": an absolute path" -- render "$M/buffer_absolute.gltf" -o '$OUT/a.png'
bad model_image_stdin      "image \"/dev/stdin\""          --within 2 -- render "$M/image_stdin.gltf" -o '$OUT/a.png'
bad model_fifo             "FIFO"                          --within 2 -- render '$GEN/fifo.obj' -o '$OUT/a.png'
bad model_fifo_texture     "FIFO"                          --within 2 -- render '$GEN/fifo_texture.obj' -o '$OUT/a.png'
bad model_fifo_buffer      "FIFO"                          --within 2 -- render '$GEN/fifo_buffer.gltf' -o '$OUT/a.png'
bad model_fifo_mtllib      "FIFO"                          --within 2 -- render '$GEN/fifo_mtllib.obj' -o '$OUT/a.png'
