# The study and its evaluation (Cole et al. 2006, §4.1): bad focal points, manifests and fixation
# logs are one line naming the option, file, line or field; nothing is written. Uses only files
# it makes in $GEN.
"$SF" study "$DATA/two_triangles.obj" -o "$GEN/study" --size 96x64 --msaa 1 --focus 2d:0.3,0.5 --focus 2d:0.7,0.5 -q
mkdir -p "$GEN/study_twin"
cp "$GEN/study/"* "$GEN/study_twin/"
mkdir -p "$GEN/study_noemph"
cp "$GEN/study/manifest.json" "$GEN/study_noemph/"
printf 'viewer,image,t,x,y\nv1,1-uniform.png,0,10,10\nv1,1-uniform.png,soon,20,20\n' >"$GEN/log_bad_t.csv"
printf 'viewer,image,x,y\nv1,1-uniform.png,10,10\n' >"$GEN/log_no_t.csv"
printf 'viewer,image,t,x,y\nv1,filler.png,0,10,10\nv1,filler.png,1,20,20\n' >"$GEN/log_fillers.csv"
printf 'viewer,image,t,x,y\nv1,1-uniform.png,0,10,10\n' >"$GEN/log_one.csv"
ffmpeg -loglevel quiet -y -f lavfi -i testsrc2=size=40x30 -frames:v 1 "$GEN/small.png"
T='$DATA/two_triangles.obj'
M='$GEN/study/manifest.json'

bad study_no_focus        "give each focal point with --focus" -- study "$T" -o '$OUT/s'
bad study_bad_focus       'expected U,V (fractions of the image from the top left), got "abc"' -- study "$T" -o '$OUT/s' --focus 2d:abc
bad study_same_names      'two focal points are named "a"' -- study "$T" -o '$OUT/s' --focus a=2d:0.3,0.5 --focus a=2d:0.7,0.5
bad study_bad_name        'focal point name "a b"'  -- study "$T" -o '$OUT/s' --focus 'a b=2d:0.3,0.5'
bad study_out_is_a_file   "exists and is not a folder" -- study "$T" -o '$OUT/existing.png' --focus 2d:0.5,0.5
bad study_pick_background "no model under that pixel" -- study "$T" -o '$OUT/s' --size 96x64 --focus at:0,0
bad study_pick_outside    "--focus at:500,5"        -- study "$T" -o '$OUT/s' --size 96x64 --focus at:500,5
bad study_bad_uniform     "--uniform-at"            -- study "$T" -o '$OUT/s' --focus 2d:0.5,0.5 --uniform-at 3
bad study_bad_proxy       "--proxy"                 -- study "$T" -o '$OUT/s' --focus 2d:0.5,0.5 --proxy itti
bad eval_nothing_asked    "give --fixations LOG.csv" -- evaluate "$M"
bad eval_not_a_manifest   "not a study manifest"    -- evaluate '$DATA/pull/house_pull.json' --proxy bms
bad eval_missing_emphasis 'emphasis map "emphasis-a.pfm"' -- evaluate '$GEN/study_noemph/manifest.json' --proxy bms
bad eval_twin_names       'a second study named "two_triangles"' -- evaluate "$M" '$GEN/study_twin/manifest.json' --proxy bms
bad eval_bad_time         'log_bad_t.csv:3: column "t": "soon" is not a finite number' -- evaluate "$M" --fixations '$GEN/log_bad_t.csv'
bad eval_no_t_column      'log_no_t.csv:1: the header has no "t" column' -- evaluate "$M" --fixations '$GEN/log_no_t.csv'
bad eval_only_fillers     "no fixation is on a stimulus of the studies given" -- evaluate "$M" --fixations '$GEN/log_fillers.csv'
bad eval_no_time          'no fixation path spends time on its stimulus (viewer "v1" on "1-uniform.png")' -- evaluate "$M" --fixations '$GEN/log_one.csv'
bad eval_csv_extension    "the extension must be one of .csv" -- evaluate "$M" --proxy bms --csv '$OUT/existing.png'
bad eval_bad_permutations "--permutations"          -- evaluate "$M" --proxy bms --permutations 0
bad eval_image_alone      "--image needs --control" -- evaluate --image '$GEN/study/1-uniform.png' --proxy bms
bad eval_image_and_study  "give it without manifests" -- evaluate "$M" --image '$GEN/study/1-uniform.png'
bad eval_control_alone    "--control and --emphasis go with --image" -- evaluate "$M" --proxy bms --control '$GEN/study/1-uniform.png'
bad eval_nothing          "give study manifests"    -- evaluate --proxy bms
bad eval_image_sizes      "the control is 40x30, the image 96x64" -- evaluate --image '$GEN/study/1-uniform.png' --control '$GEN/small.png' --emphasis '$GEN/study/emphasis-a.pfm' --proxy spectral
bad eval_emphasis_size    "emphasis-a.pfm" -- evaluate --image '$GEN/small.png' --control '$GEN/small.png' --emphasis '$GEN/study/emphasis-a.pfm' --proxy spectral
bad eval_image_no_proxy   "--image needs --proxy bms|spectral" -- evaluate --image '$GEN/small.png' --control '$GEN/small.png' --emphasis '$GEN/study/emphasis-a.pfm'
bad study_name_not_plain  '--name: study name "my house": use letters' -- study "$T" -o '$OUT/s' --focus 2d:0.5,0.5 --name 'my house'
bad eval_draw_is_a_file   "--draw" -- evaluate "$M" --proxy bms --draw '$OUT/existing.png'
