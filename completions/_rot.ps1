
using namespace System.Management.Automation
using namespace System.Management.Automation.Language

Register-ArgumentCompleter -Native -CommandName 'rot' -ScriptBlock {
    param($wordToComplete, $commandAst, $cursorPosition)

    $commandElements = $commandAst.CommandElements
    $command = @(
        'rot'
        for ($i = 1; $i -lt $commandElements.Count; $i++) {
            $element = $commandElements[$i]
            if ($element -isnot [StringConstantExpressionAst] -or
                $element.StringConstantType -ne [StringConstantType]::BareWord -or
                $element.Value.StartsWith('-') -or
                $element.Value -eq $wordToComplete) {
                break
        }
        $element.Value
    }) -join ';'

    $completions = @(switch ($command) {
        'rot' {
            [CompletionResult]::new('--generate', '--generate', [CompletionResultType]::ParameterName, 'Write a man page or a shell completion script to standard output, for packagers: man, man-SUBCOMMAND (man-convert, ...), complete-bash, complete-zsh, complete-fish, complete-powershell, complete-elvish')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('-V', '-V ', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('--version', '--version', [CompletionResultType]::ParameterName, 'Print version')
            [CompletionResult]::new('convert', 'convert', [CompletionResultType]::ParameterValue, 'Convert rotations from one form to others')
            [CompletionResult]::new('compose', 'compose', [CompletionResultType]::ParameterValue, 'Compose rotations or poses: the product L1·L2·…·Ln, Ln acting first on a vector')
            [CompletionResult]::new('invert', 'invert', [CompletionResultType]::ParameterValue, 'Invert rotations (Rᵀ, the conjugate quaternion) or poses ([Rᵀ −Rᵀt; 0 0 0 1])')
            [CompletionResult]::new('apply', 'apply', [CompletionResultType]::ParameterValue, 'Turn vectors by a rotation, R v, or move points by a pose, R p + t')
            [CompletionResult]::new('check', 'check', [CompletionResultType]::ParameterValue, 'Report what the input is: orthogonality and det, norm, axis, angle, Euler angles, and a verdict')
            [CompletionResult]::new('diff', 'diff', [CompletionResultType]::ParameterValue, 'The angle between two rotations, the axis of A⁻¹B, and for poses the distance')
            [CompletionResult]::new('hat', 'hat', [CompletionResultType]::ParameterValue, 'The skew matrix v^ of a vector (v^ u = v × u), row-major')
            [CompletionResult]::new('slerp', 'slerp', [CompletionResultType]::ParameterValue, 'The rotations (or poses) a fraction T of the way from A to B: slerp along the shorter arc')
            [CompletionResult]::new('identify', 'identify', [CompletionResultType]::ParameterValue, 'Which convention are these numbers in? The readings that give the rotation they are known to be')
            [CompletionResult]::new('ape', 'ape', [CompletionResultType]::ParameterValue, 'The absolute pose error of an estimated trajectory against a reference, as evo_ape')
            [CompletionResult]::new('rpe', 'rpe', [CompletionResultType]::ParameterValue, 'The relative pose error of an estimated trajectory against a reference, as evo_rpe')
            [CompletionResult]::new('align', 'align', [CompletionResultType]::ParameterValue, 'The transform that aligns an estimated trajectory to a reference (Umeyama), or EST aligned')
            [CompletionResult]::new('resample', 'resample', [CompletionResultType]::ParameterValue, 'A trajectory''s poses at other times: slerp of the rotation, linear translation')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'rot;convert' {
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('--from', '--from', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('-t', '-t', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--to', '--to', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--seq', '--seq', [CompletionResultType]::ParameterName, 'Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic')
            [CompletionResult]::new('--angle-order', '--angle-order', [CompletionResultType]::ParameterName, 'The values of the forms euler and t-euler by axis rather than in --seq''s order: x, y, z once each, in the order the values come, - before an angle counted the other way (xyz)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--gimbal-tolerance', '--gimbal-tolerance', [CompletionResultType]::ParameterName, 'Largest uncertainty (radians) of the first and third Euler angles near gimbal lock accepted without a warning: the input''s own error (one ulp for exact input) over the sine of the middle angle''s distance to the singularity')
            [CompletionResult]::new('--quat-sign', '--quat-sign', [CompletionResultType]::ParameterName, 'Sign of output quaternions')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--rotation-only', '--rotation-only', [CompletionResultType]::ParameterName, 'Write a pose in a rotation form, dropping its translation')
            [CompletionResult]::new('--scalar-last', '--scalar-last', [CompletionResultType]::ParameterName, 'Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input and output alike (wxyz and xyzw are quaternions in one order, whatever this says)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--passive', '--passive', [CompletionResultType]::ParameterName, 'Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;compose' {
            [CompletionResult]::new('--max-dt', '--max-dt', [CompletionResultType]::ParameterName, 'Pair each pose with the one of the other trajectory nearest in time, within this many seconds (as evo) [default: 0.01]')
            [CompletionResult]::new('--offset', '--offset', [CompletionResultType]::ParameterName, 'Seconds added to EST''s timestamps before they are paired [default: 0]')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('--from', '--from', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('-t', '-t', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--to', '--to', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--seq', '--seq', [CompletionResultType]::ParameterName, 'Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic')
            [CompletionResult]::new('--angle-order', '--angle-order', [CompletionResultType]::ParameterName, 'The values of the forms euler and t-euler by axis rather than in --seq''s order: x, y, z once each, in the order the values come, - before an angle counted the other way (xyz)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--gimbal-tolerance', '--gimbal-tolerance', [CompletionResultType]::ParameterName, 'Largest uncertainty (radians) of the first and third Euler angles near gimbal lock accepted without a warning: the input''s own error (one ulp for exact input) over the sine of the middle angle''s distance to the singularity')
            [CompletionResult]::new('--quat-sign', '--quat-sign', [CompletionResultType]::ParameterName, 'Sign of output quaternions')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--by-index', '--by-index', [CompletionResultType]::ParameterName, 'Pair the poses by their place in the files rather than by time (as files without timestamps are: KITTI)')
            [CompletionResult]::new('--interpolate', '--interpolate', [CompletionResultType]::ParameterName, 'Pair each pose of the shorter trajectory with the longer''s interpolated at its time (slerp and linear, between the two poses around it) rather than with its nearest pose (evo''s interpolation sync)')
            [CompletionResult]::new('--rotation-only', '--rotation-only', [CompletionResultType]::ParameterName, 'Write a pose in a rotation form, dropping its translation')
            [CompletionResult]::new('--scalar-last', '--scalar-last', [CompletionResultType]::ParameterName, 'Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input and output alike (wxyz and xyzw are quaternions in one order, whatever this says)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--passive', '--passive', [CompletionResultType]::ParameterName, 'Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;invert' {
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('--from', '--from', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('-t', '-t', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--to', '--to', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--seq', '--seq', [CompletionResultType]::ParameterName, 'Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic')
            [CompletionResult]::new('--angle-order', '--angle-order', [CompletionResultType]::ParameterName, 'The values of the forms euler and t-euler by axis rather than in --seq''s order: x, y, z once each, in the order the values come, - before an angle counted the other way (xyz)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--gimbal-tolerance', '--gimbal-tolerance', [CompletionResultType]::ParameterName, 'Largest uncertainty (radians) of the first and third Euler angles near gimbal lock accepted without a warning: the input''s own error (one ulp for exact input) over the sine of the middle angle''s distance to the singularity')
            [CompletionResult]::new('--quat-sign', '--quat-sign', [CompletionResultType]::ParameterName, 'Sign of output quaternions')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--rotation-only', '--rotation-only', [CompletionResultType]::ParameterName, 'Write a pose in a rotation form, dropping its translation')
            [CompletionResult]::new('--scalar-last', '--scalar-last', [CompletionResultType]::ParameterName, 'Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input and output alike (wxyz and xyzw are quaternions in one order, whatever this says)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--passive', '--passive', [CompletionResultType]::ParameterName, 'Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;apply' {
            [CompletionResult]::new('--seq', '--seq', [CompletionResultType]::ParameterName, 'Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic')
            [CompletionResult]::new('--angle-order', '--angle-order', [CompletionResultType]::ParameterName, 'The values of the forms euler and t-euler by axis rather than in --seq''s order: x, y, z once each, in the order the values come, - before an angle counted the other way (xyz)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--vector', '--vector', [CompletionResultType]::ParameterName, 'The vectors are directions, which a pose turns but does not move: R v rather than R p + t')
            [CompletionResult]::new('--scalar-last', '--scalar-last', [CompletionResultType]::ParameterName, 'Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input and output alike (wxyz and xyzw are quaternions in one order, whatever this says)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--passive', '--passive', [CompletionResultType]::ParameterName, 'Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;check' {
            [CompletionResult]::new('--max-gap', '--max-gap', [CompletionResultType]::ParameterName, 'With --trajectory: also exit 1 where two poses are further apart in time than this (seconds)')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('--from', '--from', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('--seq', '--seq', [CompletionResultType]::ParameterName, 'Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic')
            [CompletionResult]::new('--angle-order', '--angle-order', [CompletionResultType]::ParameterName, 'The values of the forms euler and t-euler by axis rather than in --seq''s order: x, y, z once each, in the order the values come, - before an angle counted the other way (xyz)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--trajectory', '--trajectory', [CompletionResultType]::ParameterName, 'Check the stream as a trajectory, in one record: its poses, duration, path length and rate, its largest gap in time, and timestamps repeated or going back (exit 1 where there are any)')
            [CompletionResult]::new('--scalar-last', '--scalar-last', [CompletionResultType]::ParameterName, 'Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input and output alike (wxyz and xyzw are quaternions in one order, whatever this says)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--passive', '--passive', [CompletionResultType]::ParameterName, 'Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;diff' {
            [CompletionResult]::new('--max-dt', '--max-dt', [CompletionResultType]::ParameterName, 'Pair each pose with the one of the other trajectory nearest in time, within this many seconds (as evo) [default: 0.01]')
            [CompletionResult]::new('--offset', '--offset', [CompletionResultType]::ParameterName, 'Seconds added to EST''s timestamps before they are paired [default: 0]')
            [CompletionResult]::new('--max-angle', '--max-angle', [CompletionResultType]::ParameterName, 'Exit with status 1 when an angle exceeds this (radians unless --degrees or a suffix)')
            [CompletionResult]::new('--max', '--max', [CompletionResultType]::ParameterName, 'The same as --max-angle')
            [CompletionResult]::new('--max-distance', '--max-distance', [CompletionResultType]::ParameterName, 'Exit with status 1 when the distance between two poses'' translations exceeds this')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('--from', '--from', [CompletionResultType]::ParameterName, 'The form of the input (forms below) [default: the form the input names: CSV columns, JSON keys, a trajectory format; for text, quat where - is an operand]')
            [CompletionResult]::new('--seq', '--seq', [CompletionResultType]::ParameterName, 'Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic')
            [CompletionResult]::new('--angle-order', '--angle-order', [CompletionResultType]::ParameterName, 'The values of the forms euler and t-euler by axis rather than in --seq''s order: x, y, z once each, in the order the values come, - before an angle counted the other way (xyz)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--by-index', '--by-index', [CompletionResultType]::ParameterName, 'Pair the poses by their place in the files rather than by time (as files without timestamps are: KITTI)')
            [CompletionResult]::new('--interpolate', '--interpolate', [CompletionResultType]::ParameterName, 'Pair each pose of the shorter trajectory with the longer''s interpolated at its time (slerp and linear, between the two poses around it) rather than with its nearest pose (evo''s interpolation sync)')
            [CompletionResult]::new('--scalar-last', '--scalar-last', [CompletionResultType]::ParameterName, 'Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input and output alike (wxyz and xyzw are quaternions in one order, whatever this says)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--passive', '--passive', [CompletionResultType]::ParameterName, 'Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;hat' {
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;slerp' {
            [CompletionResult]::new('--steps', '--steps', [CompletionResultType]::ParameterName, 'N rotations evenly spaced from A to B, both included, rather than fractions T')
            [CompletionResult]::new('-t', '-t', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--to', '--to', [CompletionResultType]::ParameterName, 'The forms of the output, comma-separated or repeated; their values share each output record (implied by a trajectory output: -o tum, kitti, euroc)')
            [CompletionResult]::new('--seq', '--seq', [CompletionResultType]::ParameterName, 'Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic')
            [CompletionResult]::new('--angle-order', '--angle-order', [CompletionResultType]::ParameterName, 'The values of the forms euler and t-euler by axis rather than in --seq''s order: x, y, z once each, in the order the values come, - before an angle counted the other way (xyz)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--gimbal-tolerance', '--gimbal-tolerance', [CompletionResultType]::ParameterName, 'Largest uncertainty (radians) of the first and third Euler angles near gimbal lock accepted without a warning: the input''s own error (one ulp for exact input) over the sine of the middle angle''s distance to the singularity')
            [CompletionResult]::new('--quat-sign', '--quat-sign', [CompletionResultType]::ParameterName, 'Sign of output quaternions')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('--rotation-only', '--rotation-only', [CompletionResultType]::ParameterName, 'Write a pose in a rotation form, dropping its translation')
            [CompletionResult]::new('--scalar-last', '--scalar-last', [CompletionResultType]::ParameterName, 'Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input and output alike (wxyz and xyzw are quaternions in one order, whatever this says)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees, for input and output (a value''s own suffix still wins)')
            [CompletionResult]::new('--passive', '--passive', [CompletionResultType]::ParameterName, 'Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;identify' {
            [CompletionResult]::new('--as', '--as', [CompletionResultType]::ParameterName, 'The rotation or pose the values are known to be, a literal (quat:w,x,y,z, ZYX:30deg,20deg,10deg)')
            [CompletionResult]::new('--tolerance', '--tolerance', [CompletionResultType]::ParameterName, 'The largest residual angle of a reading that fits (radians unless a suffix) [default: two quanta of the least precise number given: 2e-4 for four decimals]')
            [CompletionResult]::new('-f', '-f', [CompletionResultType]::ParameterName, 'The form of the known rotation in a stream [default: the one its CSV columns or JSON keys name]')
            [CompletionResult]::new('--from', '--from', [CompletionResultType]::ParameterName, 'The form of the known rotation in a stream [default: the one its CSV columns or JSON keys name]')
            [CompletionResult]::new('--world', '--world', [CompletionResultType]::ParameterName, 'Re-express the reference frame: from one axis convention to another (enu:ned)')
            [CompletionResult]::new('--body', '--body', [CompletionResultType]::ParameterName, 'Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)')
            [CompletionResult]::new('--axes', '--axes', [CompletionResultType]::ParameterName, 'Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'Input format [default: what the input says: JSON where it starts with { or [, CSV where its first line is a header of names, TUM or EuRoC where it has their header; else from the --file extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each (-i euroc,tum)')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: from the --out extension, else the input''s]')
            [CompletionResult]::new('--format', '--format', [CompletionResultType]::ParameterName, 'Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum')
            [CompletionResult]::new('--file', '--file', [CompletionResultType]::ParameterName, 'Read from this file rather than standard input (- is standard input)')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output (- is standard output)')
            [CompletionResult]::new('--columns', '--columns', [CompletionResultType]::ParameterName, 'CSV columns of the values read, in the form''s order [default: the form''s own: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]')
            [CompletionResult]::new('--key', '--key', [CompletionResultType]::ParameterName, 'JSON key of the member read [default: the form''s own: quat, quat_xyzw, matrix, axis_angle, rotvec, ypr, rpy, euler_SEQ, tq, ...]')
            [CompletionResult]::new('--delimiter', '--delimiter', [CompletionResultType]::ParameterName, 'CSV delimiter: one character, or tab [default: the header''s (a comma, a tab or a semicolon), tab for .tsv files, else ,]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of a TUM or EuRoC input''s timestamps, where the file does not hold its format''s (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write; for two trajectory files, one for both or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--on-error', '--on-error', [CompletionResultType]::ParameterName, 'What to do with a bad record')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'The known rotation''s angles (--as, and a stream''s) are in degrees where they carry no unit')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'The known rotation''s angles (--as, and a stream''s) are in degrees where they carry no unit')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--no-header', '--no-header', [CompletionResultType]::ParameterName, 'CSV without a header: the values read are the first fields, and no header is written')
            [CompletionResult]::new('--keep-input', '--keep-input', [CompletionResultType]::ParameterName, 'Keep the input''s columns (members) of the values read, and add the output''s after them')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;ape' {
            [CompletionResult]::new('-r', '-r', [CompletionResultType]::ParameterName, 'The error of each pair: trans (metres), angle (radians, or degrees with -d), full or rot (evo''s matrix norms)')
            [CompletionResult]::new('--relation', '--relation', [CompletionResultType]::ParameterName, 'The error of each pair: trans (metres), angle (radians, or degrees with -d), full or rot (evo''s matrix norms)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'The formats of GT and EST: one for both, or one each (-i euroc,tum) [default: what each file says: its header, its first bytes, its extension]')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'The formats of GT and EST: one for both, or one each (-i euroc,tum) [default: what each file says: its header, its first bytes, its extension]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of TUM or EuRoC timestamps, where a file does not hold its format''s: one for both, or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--max-dt', '--max-dt', [CompletionResultType]::ParameterName, 'Pair each pose with the one of the other trajectory nearest in time, within this many seconds (as evo) [default: 0.01]')
            [CompletionResult]::new('--offset', '--offset', [CompletionResultType]::ParameterName, 'Seconds added to EST''s timestamps before they are paired [default: 0]')
            [CompletionResult]::new('--align', '--align', [CompletionResultType]::ParameterName, 'Align EST to GT before comparing: se3 (rotation and translation, Umeyama), sim3 (and scale), posyaw (a turn about z and a translation, for visual-inertial odometry), origin (the first poses made one), none')
            [CompletionResult]::new('--align-first', '--align-first', [CompletionResultType]::ParameterName, 'Align with only the first N pairs (posyaw with 1: by the yaw of the first poses)')
            [CompletionResult]::new('--max-rmse', '--max-rmse', [CompletionResultType]::ParameterName, 'Exit with status 1 when the rmse exceeds this')
            [CompletionResult]::new('--max-mean', '--max-mean', [CompletionResultType]::ParameterName, 'Exit with status 1 when the mean exceeds this')
            [CompletionResult]::new('--max', '--max', [CompletionResultType]::ParameterName, 'Exit with status 1 when the largest error exceeds this')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('--per-pose', '--per-pose', [CompletionResultType]::ParameterName, 'Write each pair''s error to this file too, with GT''s timestamp as written (CSV, or JSON for a .json file), for plotting elsewhere')
            [CompletionResult]::new('--plot', '--plot', [CompletionResultType]::ParameterName, 'Draw the trajectories from above (EST coloured by its error) and the error over time, with its rmse, mean and median, into this SVG file')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees: of --relation angle, and of --max and the other limits')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees: of --relation angle, and of --max and the other limits')
            [CompletionResult]::new('--by-index', '--by-index', [CompletionResultType]::ParameterName, 'Pair the poses by their place in the files rather than by time (as files without timestamps are: KITTI)')
            [CompletionResult]::new('--interpolate', '--interpolate', [CompletionResultType]::ParameterName, 'Pair each pose of the shorter trajectory with the longer''s interpolated at its time (slerp and linear, between the two poses around it) rather than with its nearest pose (evo''s interpolation sync)')
            [CompletionResult]::new('-a', '-a', [CompletionResultType]::ParameterName, 'The same as --align se3 (evo''s -a); with -s, --align sim3')
            [CompletionResult]::new('-s', '-s', [CompletionResultType]::ParameterName, 'With -a: correct the scale too, --align sim3 (evo''s -s)')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;rpe' {
            [CompletionResult]::new('-r', '-r', [CompletionResultType]::ParameterName, 'The error of each pair: trans (metres), angle (radians, or degrees with -d), full or rot (evo''s matrix norms)')
            [CompletionResult]::new('--relation', '--relation', [CompletionResultType]::ParameterName, 'The error of each pair: trans (metres), angle (radians, or degrees with -d), full or rot (evo''s matrix norms)')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'The formats of GT and EST: one for both, or one each (-i euroc,tum) [default: what each file says: its header, its first bytes, its extension]')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'The formats of GT and EST: one for both, or one each (-i euroc,tum) [default: what each file says: its header, its first bytes, its extension]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of TUM or EuRoC timestamps, where a file does not hold its format''s: one for both, or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--max-dt', '--max-dt', [CompletionResultType]::ParameterName, 'Pair each pose with the one of the other trajectory nearest in time, within this many seconds (as evo) [default: 0.01]')
            [CompletionResult]::new('--offset', '--offset', [CompletionResultType]::ParameterName, 'Seconds added to EST''s timestamps before they are paired [default: 0]')
            [CompletionResult]::new('--align', '--align', [CompletionResultType]::ParameterName, 'Align EST to GT before comparing: se3 (rotation and translation, Umeyama), sim3 (and scale), posyaw (a turn about z and a translation, for visual-inertial odometry), origin (the first poses made one), none')
            [CompletionResult]::new('--align-first', '--align-first', [CompletionResultType]::ParameterName, 'Align with only the first N pairs (posyaw with 1: by the yaw of the first poses)')
            [CompletionResult]::new('--max-rmse', '--max-rmse', [CompletionResultType]::ParameterName, 'Exit with status 1 when the rmse exceeds this')
            [CompletionResult]::new('--max-mean', '--max-mean', [CompletionResultType]::ParameterName, 'Exit with status 1 when the mean exceeds this')
            [CompletionResult]::new('--max', '--max', [CompletionResultType]::ParameterName, 'Exit with status 1 when the largest error exceeds this')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('--per-pose', '--per-pose', [CompletionResultType]::ParameterName, 'Write each pair''s error to this file too, with GT''s timestamp as written (CSV, or JSON for a .json file), for plotting elsewhere')
            [CompletionResult]::new('--plot', '--plot', [CompletionResultType]::ParameterName, 'Draw the trajectories from above (EST coloured by its error) and the error over time, with its rmse, mean and median, into this SVG file')
            [CompletionResult]::new('--delta', '--delta', [CompletionResultType]::ParameterName, 'The step between the poses of a relative motion, in --delta-unit')
            [CompletionResult]::new('--delta-unit', '--delta-unit', [CompletionResultType]::ParameterName, 'The unit of --delta: frames (poses), m (path length), rad or deg (accumulated rotation)')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees: of --relation angle, and of --max and the other limits')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees: of --relation angle, and of --max and the other limits')
            [CompletionResult]::new('--by-index', '--by-index', [CompletionResultType]::ParameterName, 'Pair the poses by their place in the files rather than by time (as files without timestamps are: KITTI)')
            [CompletionResult]::new('--interpolate', '--interpolate', [CompletionResultType]::ParameterName, 'Pair each pose of the shorter trajectory with the longer''s interpolated at its time (slerp and linear, between the two poses around it) rather than with its nearest pose (evo''s interpolation sync)')
            [CompletionResult]::new('-a', '-a', [CompletionResultType]::ParameterName, 'The same as --align se3 (evo''s -a); with -s, --align sim3')
            [CompletionResult]::new('-s', '-s', [CompletionResultType]::ParameterName, 'With -a: correct the scale too, --align sim3 (evo''s -s)')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--all-pairs', '--all-pairs', [CompletionResultType]::ParameterName, 'Every pair of poses --delta apart, not only consecutive steps')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;align' {
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'The formats of GT and EST: one for both, or one each (-i euroc,tum) [default: what each file says: its header, its first bytes, its extension]')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'The formats of GT and EST: one for both, or one each (-i euroc,tum) [default: what each file says: its header, its first bytes, its extension]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of TUM or EuRoC timestamps, where a file does not hold its format''s: one for both, or one each (--stamp-unit s,ns)')
            [CompletionResult]::new('--max-dt', '--max-dt', [CompletionResultType]::ParameterName, 'Pair each pose with the one of the other trajectory nearest in time, within this many seconds (as evo) [default: 0.01]')
            [CompletionResult]::new('--offset', '--offset', [CompletionResultType]::ParameterName, 'Seconds added to EST''s timestamps before they are paired [default: 0]')
            [CompletionResult]::new('--align', '--align', [CompletionResultType]::ParameterName, 'Align EST to GT before comparing: se3 (rotation and translation, Umeyama), sim3 (and scale), posyaw (a turn about z and a translation, for visual-inertial odometry), origin (the first poses made one), none')
            [CompletionResult]::new('--align-first', '--align-first', [CompletionResultType]::ParameterName, 'Align with only the first N pairs (posyaw with 1: by the yaw of the first poses)')
            [CompletionResult]::new('-t', '-t', [CompletionResultType]::ParameterName, 'The form the transform is written in (a pose form: tq, pose, pose34, t-euler, ...; with sim3, its scale first) [default: tq]')
            [CompletionResult]::new('--to', '--to', [CompletionResultType]::ParameterName, 'The form the transform is written in (a pose form: tq, pose, pose34, t-euler, ...; with sim3, its scale first) [default: tq]')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('--by-index', '--by-index', [CompletionResultType]::ParameterName, 'Pair the poses by their place in the files rather than by time (as files without timestamps are: KITTI)')
            [CompletionResult]::new('--interpolate', '--interpolate', [CompletionResultType]::ParameterName, 'Pair each pose of the shorter trajectory with the longer''s interpolated at its time (slerp and linear, between the two poses around it) rather than with its nearest pose (evo''s interpolation sync)')
            [CompletionResult]::new('-a', '-a', [CompletionResultType]::ParameterName, 'The same as --align se3 (evo''s -a); with -s, --align sim3')
            [CompletionResult]::new('-s', '-s', [CompletionResultType]::ParameterName, 'With -a: correct the scale too, --align sim3 (evo''s -s)')
            [CompletionResult]::new('--apply', '--apply', [CompletionResultType]::ParameterName, 'Write EST aligned, S·EST, in its own format and form, rather than S')
            [CompletionResult]::new('-d', '-d', [CompletionResultType]::ParameterName, 'Angles in degrees: of the transform''s Euler angles (--to t-euler), and with --apply of EST''s')
            [CompletionResult]::new('--degrees', '--degrees', [CompletionResultType]::ParameterName, 'Angles in degrees: of the transform''s Euler angles (--to t-euler), and with --apply of EST''s')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;resample' {
            [CompletionResult]::new('--at', '--at', [CompletionResultType]::ParameterName, 'The times to resample at: those of another trajectory, or of a file of timestamps (the first number of each line; lines starting with # skipped)')
            [CompletionResult]::new('--rate', '--rate', [CompletionResultType]::ParameterName, 'Evenly spaced times, this many a second, from the first pose''s time to the last''s')
            [CompletionResult]::new('-i', '-i', [CompletionResultType]::ParameterName, 'The format of FILE [default: what it says]')
            [CompletionResult]::new('--input', '--input', [CompletionResultType]::ParameterName, 'The format of FILE [default: what it says]')
            [CompletionResult]::new('--stamp-unit', '--stamp-unit', [CompletionResultType]::ParameterName, 'The unit of TUM or EuRoC timestamps, where the file does not hold its format''s')
            [CompletionResult]::new('-o', '-o', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--output', '--output', [CompletionResultType]::ParameterName, 'Output format [default: text (key=value) for statistics and transforms; poses in their trajectory''s own format]')
            [CompletionResult]::new('--out', '--out', [CompletionResultType]::ParameterName, 'Write to this file rather than standard output')
            [CompletionResult]::new('--precision', '--precision', [CompletionResultType]::ParameterName, 'Round output to N decimals, for people (default: shortest exact round-trip)')
            [CompletionResult]::new('--strict', '--strict', [CompletionResultType]::ParameterName, 'Turn every warning into an error (exit 1)')
            [CompletionResult]::new('-q', '-q', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('--quiet', '--quiet', [CompletionResultType]::ParameterName, 'Do not print warnings')
            [CompletionResult]::new('-h', '-h', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            [CompletionResult]::new('--help', '--help', [CompletionResultType]::ParameterName, 'Print help (see more with ''--help'')')
            break
        }
        'rot;help' {
            [CompletionResult]::new('convert', 'convert', [CompletionResultType]::ParameterValue, 'Convert rotations from one form to others')
            [CompletionResult]::new('compose', 'compose', [CompletionResultType]::ParameterValue, 'Compose rotations or poses: the product L1·L2·…·Ln, Ln acting first on a vector')
            [CompletionResult]::new('invert', 'invert', [CompletionResultType]::ParameterValue, 'Invert rotations (Rᵀ, the conjugate quaternion) or poses ([Rᵀ −Rᵀt; 0 0 0 1])')
            [CompletionResult]::new('apply', 'apply', [CompletionResultType]::ParameterValue, 'Turn vectors by a rotation, R v, or move points by a pose, R p + t')
            [CompletionResult]::new('check', 'check', [CompletionResultType]::ParameterValue, 'Report what the input is: orthogonality and det, norm, axis, angle, Euler angles, and a verdict')
            [CompletionResult]::new('diff', 'diff', [CompletionResultType]::ParameterValue, 'The angle between two rotations, the axis of A⁻¹B, and for poses the distance')
            [CompletionResult]::new('hat', 'hat', [CompletionResultType]::ParameterValue, 'The skew matrix v^ of a vector (v^ u = v × u), row-major')
            [CompletionResult]::new('slerp', 'slerp', [CompletionResultType]::ParameterValue, 'The rotations (or poses) a fraction T of the way from A to B: slerp along the shorter arc')
            [CompletionResult]::new('identify', 'identify', [CompletionResultType]::ParameterValue, 'Which convention are these numbers in? The readings that give the rotation they are known to be')
            [CompletionResult]::new('ape', 'ape', [CompletionResultType]::ParameterValue, 'The absolute pose error of an estimated trajectory against a reference, as evo_ape')
            [CompletionResult]::new('rpe', 'rpe', [CompletionResultType]::ParameterValue, 'The relative pose error of an estimated trajectory against a reference, as evo_rpe')
            [CompletionResult]::new('align', 'align', [CompletionResultType]::ParameterValue, 'The transform that aligns an estimated trajectory to a reference (Umeyama), or EST aligned')
            [CompletionResult]::new('resample', 'resample', [CompletionResultType]::ParameterValue, 'A trajectory''s poses at other times: slerp of the rotation, linear translation')
            [CompletionResult]::new('help', 'help', [CompletionResultType]::ParameterValue, 'Print this message or the help of the given subcommand(s)')
            break
        }
        'rot;help;convert' {
            break
        }
        'rot;help;compose' {
            break
        }
        'rot;help;invert' {
            break
        }
        'rot;help;apply' {
            break
        }
        'rot;help;check' {
            break
        }
        'rot;help;diff' {
            break
        }
        'rot;help;hat' {
            break
        }
        'rot;help;slerp' {
            break
        }
        'rot;help;identify' {
            break
        }
        'rot;help;ape' {
            break
        }
        'rot;help;rpe' {
            break
        }
        'rot;help;align' {
            break
        }
        'rot;help;resample' {
            break
        }
        'rot;help;help' {
            break
        }
    })

    $completions.Where{ $_.CompletionText -like "$wordToComplete*" } |
        Sort-Object -Property ListItemText
}
