
use builtin;
use str;

set edit:completion:arg-completer[rot] = {|@words|
    fn spaces {|n|
        builtin:repeat $n ' ' | str:join ''
    }
    fn cand {|text desc|
        edit:complex-candidate $text &display=$text' '(spaces (- 14 (wcswidth $text)))$desc
    }
    var command = 'rot'
    for word $words[1..-1] {
        if (str:has-prefix $word '-') {
            break
        }
        set command = $command';'$word
    }
    var completions = [
        &'rot'= {
            cand --generate 'Write a man page or a shell completion script to standard output, for packagers: man, man-SUBCOMMAND (man-convert, ...), complete-bash, complete-zsh, complete-fish, complete-powershell, complete-elvish'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
            cand -V 'Print version'
            cand --version 'Print version'
            cand convert 'Convert rotations from one form to others'
            cand compose 'Compose rotations: the product L1·L2·…·Ln, Ln acting first on a vector'
            cand invert 'Invert rotations: Rᵀ, the conjugate quaternion'
            cand apply 'Turn vectors by a rotation: R v'
            cand check 'Report what the input is: orthogonality and det, norm, axis, angle, Euler angles, and a verdict'
            cand diff 'The angle between two rotations, and the axis of A⁻¹B'
            cand hat 'The skew matrix v^ of a vector (v^ u = v × u), row-major'
            cand help 'Print this message or the help of the given subcommand(s)'
        }
        &'rot;convert'= {
            cand -f 'The form of the input (forms below)'
            cand --from 'The form of the input (forms below)'
            cand -t 'The forms of the output, comma-separated or repeated; their values share each output line'
            cand --to 'The forms of the output, comma-separated or repeated; their values share each output line'
            cand --seq 'Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic'
            cand --precision 'Round output to N decimals, for people (default: shortest exact round-trip)'
            cand --tolerance 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning'
            cand --gimbal-tolerance 'Distance to gimbal lock (radians) within which Euler output gets a warning'
            cand -i 'Input format [default: from the --file extension, else text]'
            cand --input 'Input format [default: from the --file extension, else text]'
            cand -o 'Output format [default: from the --out extension, else the input''s]'
            cand --output 'Output format [default: from the --out extension, else the input''s]'
            cand --file 'Read from this file rather than standard input (- is standard input)'
            cand --out 'Write to this file rather than standard output (- is standard output)'
            cand --columns 'CSV columns of the rotation''s values, in the form''s order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]'
            cand --delimiter 'CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]'
            cand --on-error 'What to do with a bad record'
            cand --quat-sign 'Sign of output quaternions'
            cand --scalar-last 'Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z'
            cand -d 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --degrees 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --strict 'Turn every warning into an error (exit 1)'
            cand -q 'Do not print warnings'
            cand --quiet 'Do not print warnings'
            cand --no-header 'CSV without a header: the rotation is the first fields, and no header is written'
            cand --keep-input 'Keep the input''s rotation columns, and add the output''s after them'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
        }
        &'rot;compose'= {
            cand -f 'The form of the rotations read for - [default: quat]'
            cand --from 'The form of the rotations read for - [default: quat]'
            cand -t 'The forms of the output, comma-separated or repeated'
            cand --to 'The forms of the output, comma-separated or repeated'
            cand --seq 'Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic'
            cand --precision 'Round output to N decimals, for people (default: shortest exact round-trip)'
            cand --tolerance 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning'
            cand --gimbal-tolerance 'Distance to gimbal lock (radians) within which Euler output gets a warning'
            cand -i 'Input format [default: from the --file extension, else text]'
            cand --input 'Input format [default: from the --file extension, else text]'
            cand -o 'Output format [default: from the --out extension, else the input''s]'
            cand --output 'Output format [default: from the --out extension, else the input''s]'
            cand --file 'Read from this file rather than standard input (- is standard input)'
            cand --out 'Write to this file rather than standard output (- is standard output)'
            cand --columns 'CSV columns of the rotation''s values, in the form''s order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]'
            cand --delimiter 'CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]'
            cand --on-error 'What to do with a bad record'
            cand --quat-sign 'Sign of output quaternions'
            cand --scalar-last 'Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z'
            cand -d 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --degrees 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --strict 'Turn every warning into an error (exit 1)'
            cand -q 'Do not print warnings'
            cand --quiet 'Do not print warnings'
            cand --no-header 'CSV without a header: the rotation is the first fields, and no header is written'
            cand --keep-input 'Keep the input''s rotation columns, and add the output''s after them'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
        }
        &'rot;invert'= {
            cand -f 'The form of the input'
            cand --from 'The form of the input'
            cand -t 'The forms of the output, comma-separated or repeated [default: the input''s]'
            cand --to 'The forms of the output, comma-separated or repeated [default: the input''s]'
            cand --seq 'Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic'
            cand --precision 'Round output to N decimals, for people (default: shortest exact round-trip)'
            cand --tolerance 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning'
            cand --gimbal-tolerance 'Distance to gimbal lock (radians) within which Euler output gets a warning'
            cand -i 'Input format [default: from the --file extension, else text]'
            cand --input 'Input format [default: from the --file extension, else text]'
            cand -o 'Output format [default: from the --out extension, else the input''s]'
            cand --output 'Output format [default: from the --out extension, else the input''s]'
            cand --file 'Read from this file rather than standard input (- is standard input)'
            cand --out 'Write to this file rather than standard output (- is standard output)'
            cand --columns 'CSV columns of the rotation''s values, in the form''s order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]'
            cand --delimiter 'CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]'
            cand --on-error 'What to do with a bad record'
            cand --quat-sign 'Sign of output quaternions'
            cand --scalar-last 'Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z'
            cand -d 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --degrees 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --strict 'Turn every warning into an error (exit 1)'
            cand -q 'Do not print warnings'
            cand --quiet 'Do not print warnings'
            cand --no-header 'CSV without a header: the rotation is the first fields, and no header is written'
            cand --keep-input 'Keep the input''s rotation columns, and add the output''s after them'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
        }
        &'rot;apply'= {
            cand --seq 'Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic'
            cand --precision 'Round output to N decimals, for people (default: shortest exact round-trip)'
            cand --tolerance 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning'
            cand --gimbal-tolerance 'Distance to gimbal lock (radians) within which Euler output gets a warning'
            cand -i 'Input format [default: from the --file extension, else text]'
            cand --input 'Input format [default: from the --file extension, else text]'
            cand -o 'Output format [default: from the --out extension, else the input''s]'
            cand --output 'Output format [default: from the --out extension, else the input''s]'
            cand --file 'Read from this file rather than standard input (- is standard input)'
            cand --out 'Write to this file rather than standard output (- is standard output)'
            cand --columns 'CSV columns of the rotation''s values, in the form''s order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]'
            cand --delimiter 'CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]'
            cand --on-error 'What to do with a bad record'
            cand --quat-sign 'Sign of output quaternions'
            cand --scalar-last 'Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z'
            cand -d 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --degrees 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --strict 'Turn every warning into an error (exit 1)'
            cand -q 'Do not print warnings'
            cand --quiet 'Do not print warnings'
            cand --no-header 'CSV without a header: the rotation is the first fields, and no header is written'
            cand --keep-input 'Keep the input''s rotation columns, and add the output''s after them'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
        }
        &'rot;check'= {
            cand -f 'The form of the input'
            cand --from 'The form of the input'
            cand --seq 'Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic'
            cand --precision 'Round output to N decimals, for people (default: shortest exact round-trip)'
            cand --tolerance 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning'
            cand --gimbal-tolerance 'Distance to gimbal lock (radians) within which Euler output gets a warning'
            cand -i 'Input format [default: from the --file extension, else text]'
            cand --input 'Input format [default: from the --file extension, else text]'
            cand -o 'Output format [default: from the --out extension, else the input''s]'
            cand --output 'Output format [default: from the --out extension, else the input''s]'
            cand --file 'Read from this file rather than standard input (- is standard input)'
            cand --out 'Write to this file rather than standard output (- is standard output)'
            cand --columns 'CSV columns of the rotation''s values, in the form''s order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]'
            cand --delimiter 'CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]'
            cand --on-error 'What to do with a bad record'
            cand --quat-sign 'Sign of output quaternions'
            cand --scalar-last 'Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z'
            cand -d 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --degrees 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --strict 'Turn every warning into an error (exit 1)'
            cand -q 'Do not print warnings'
            cand --quiet 'Do not print warnings'
            cand --no-header 'CSV without a header: the rotation is the first fields, and no header is written'
            cand --keep-input 'Keep the input''s rotation columns, and add the output''s after them'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
        }
        &'rot;diff'= {
            cand --max 'Exit with status 1 when an angle exceeds this (radians unless --degrees or a suffix)'
            cand -f 'The form of the rotations read for - [default: quat]'
            cand --from 'The form of the rotations read for - [default: quat]'
            cand --seq 'Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic'
            cand --precision 'Round output to N decimals, for people (default: shortest exact round-trip)'
            cand --tolerance 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning'
            cand --gimbal-tolerance 'Distance to gimbal lock (radians) within which Euler output gets a warning'
            cand -i 'Input format [default: from the --file extension, else text]'
            cand --input 'Input format [default: from the --file extension, else text]'
            cand -o 'Output format [default: from the --out extension, else the input''s]'
            cand --output 'Output format [default: from the --out extension, else the input''s]'
            cand --file 'Read from this file rather than standard input (- is standard input)'
            cand --out 'Write to this file rather than standard output (- is standard output)'
            cand --columns 'CSV columns of the rotation''s values, in the form''s order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]'
            cand --delimiter 'CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]'
            cand --on-error 'What to do with a bad record'
            cand --quat-sign 'Sign of output quaternions'
            cand --scalar-last 'Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z'
            cand -d 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --degrees 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --strict 'Turn every warning into an error (exit 1)'
            cand -q 'Do not print warnings'
            cand --quiet 'Do not print warnings'
            cand --no-header 'CSV without a header: the rotation is the first fields, and no header is written'
            cand --keep-input 'Keep the input''s rotation columns, and add the output''s after them'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
        }
        &'rot;hat'= {
            cand --seq 'Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic'
            cand --precision 'Round output to N decimals, for people (default: shortest exact round-trip)'
            cand --tolerance 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning'
            cand --gimbal-tolerance 'Distance to gimbal lock (radians) within which Euler output gets a warning'
            cand -i 'Input format [default: from the --file extension, else text]'
            cand --input 'Input format [default: from the --file extension, else text]'
            cand -o 'Output format [default: from the --out extension, else the input''s]'
            cand --output 'Output format [default: from the --out extension, else the input''s]'
            cand --file 'Read from this file rather than standard input (- is standard input)'
            cand --out 'Write to this file rather than standard output (- is standard output)'
            cand --columns 'CSV columns of the rotation''s values, in the form''s order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]'
            cand --delimiter 'CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]'
            cand --on-error 'What to do with a bad record'
            cand --quat-sign 'Sign of output quaternions'
            cand --scalar-last 'Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z'
            cand -d 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --degrees 'Angles in degrees, for input and output (a value''s own suffix still wins)'
            cand --strict 'Turn every warning into an error (exit 1)'
            cand -q 'Do not print warnings'
            cand --quiet 'Do not print warnings'
            cand --no-header 'CSV without a header: the rotation is the first fields, and no header is written'
            cand --keep-input 'Keep the input''s rotation columns, and add the output''s after them'
            cand -h 'Print help (see more with ''--help'')'
            cand --help 'Print help (see more with ''--help'')'
        }
        &'rot;help'= {
            cand convert 'Convert rotations from one form to others'
            cand compose 'Compose rotations: the product L1·L2·…·Ln, Ln acting first on a vector'
            cand invert 'Invert rotations: Rᵀ, the conjugate quaternion'
            cand apply 'Turn vectors by a rotation: R v'
            cand check 'Report what the input is: orthogonality and det, norm, axis, angle, Euler angles, and a verdict'
            cand diff 'The angle between two rotations, and the axis of A⁻¹B'
            cand hat 'The skew matrix v^ of a vector (v^ u = v × u), row-major'
            cand help 'Print this message or the help of the given subcommand(s)'
        }
        &'rot;help;convert'= {
        }
        &'rot;help;compose'= {
        }
        &'rot;help;invert'= {
        }
        &'rot;help;apply'= {
        }
        &'rot;help;check'= {
        }
        &'rot;help;diff'= {
        }
        &'rot;help;hat'= {
        }
        &'rot;help;help'= {
        }
    ]
    $completions[$command]
}
