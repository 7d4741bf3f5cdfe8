_rot() {
    local i cur prev opts cmd
    COMPREPLY=()
    if [[ "${BASH_VERSINFO[0]}" -ge 4 ]]; then
        cur="$2"
    else
        cur="${COMP_WORDS[COMP_CWORD]}"
    fi
    prev="$3"
    cmd=""
    opts=""

    for i in "${COMP_WORDS[@]:0:COMP_CWORD}"
    do
        case "${cmd},${i}" in
            ",$1")
                cmd="rot"
                ;;
            rot,align)
                cmd="rot__subcmd__align"
                ;;
            rot,align-vectors)
                cmd="rot__subcmd__align__subcmd__vectors"
                ;;
            rot,ape)
                cmd="rot__subcmd__ape"
                ;;
            rot,apply)
                cmd="rot__subcmd__apply"
                ;;
            rot,check)
                cmd="rot__subcmd__check"
                ;;
            rot,compose)
                cmd="rot__subcmd__compose"
                ;;
            rot,convert)
                cmd="rot__subcmd__convert"
                ;;
            rot,diff)
                cmd="rot__subcmd__diff"
                ;;
            rot,hat)
                cmd="rot__subcmd__hat"
                ;;
            rot,help)
                cmd="rot__subcmd__help"
                ;;
            rot,identify)
                cmd="rot__subcmd__identify"
                ;;
            rot,invert)
                cmd="rot__subcmd__invert"
                ;;
            rot,mean)
                cmd="rot__subcmd__mean"
                ;;
            rot,random)
                cmd="rot__subcmd__random"
                ;;
            rot,resample)
                cmd="rot__subcmd__resample"
                ;;
            rot,rpe)
                cmd="rot__subcmd__rpe"
                ;;
            rot,slerp)
                cmd="rot__subcmd__slerp"
                ;;
            rot__subcmd__help,align)
                cmd="rot__subcmd__help__subcmd__align"
                ;;
            rot__subcmd__help,align-vectors)
                cmd="rot__subcmd__help__subcmd__align__subcmd__vectors"
                ;;
            rot__subcmd__help,ape)
                cmd="rot__subcmd__help__subcmd__ape"
                ;;
            rot__subcmd__help,apply)
                cmd="rot__subcmd__help__subcmd__apply"
                ;;
            rot__subcmd__help,check)
                cmd="rot__subcmd__help__subcmd__check"
                ;;
            rot__subcmd__help,compose)
                cmd="rot__subcmd__help__subcmd__compose"
                ;;
            rot__subcmd__help,convert)
                cmd="rot__subcmd__help__subcmd__convert"
                ;;
            rot__subcmd__help,diff)
                cmd="rot__subcmd__help__subcmd__diff"
                ;;
            rot__subcmd__help,hat)
                cmd="rot__subcmd__help__subcmd__hat"
                ;;
            rot__subcmd__help,help)
                cmd="rot__subcmd__help__subcmd__help"
                ;;
            rot__subcmd__help,identify)
                cmd="rot__subcmd__help__subcmd__identify"
                ;;
            rot__subcmd__help,invert)
                cmd="rot__subcmd__help__subcmd__invert"
                ;;
            rot__subcmd__help,mean)
                cmd="rot__subcmd__help__subcmd__mean"
                ;;
            rot__subcmd__help,random)
                cmd="rot__subcmd__help__subcmd__random"
                ;;
            rot__subcmd__help,resample)
                cmd="rot__subcmd__help__subcmd__resample"
                ;;
            rot__subcmd__help,rpe)
                cmd="rot__subcmd__help__subcmd__rpe"
                ;;
            rot__subcmd__help,slerp)
                cmd="rot__subcmd__help__subcmd__slerp"
                ;;
            *)
                ;;
        esac
    done

    case "${cmd}" in
        rot)
            opts="-h -V --generate --help --version convert compose invert apply check diff hat slerp mean random align-vectors identify ape rpe align resample help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 1 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --generate)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__align)
            opts="-i -a -s -t -d -o -q -h --input --stamp-unit --max-dt --offset --by-index --interpolate --align --align-first --to --apply --degrees --output --out --precision --strict --quiet --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --max-dt)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --offset)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --align)
                    COMPREPLY=($(compgen -W "none se3 sim3 origin posyaw" -- "${cur}"))
                    return 0
                    ;;
                --align-first)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__align__subcmd__vectors)
            opts="-t -d -q -i -o -h --points --scale --weights --to --rotation-only --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --gimbal-tolerance --quat-sign --euler-continuity --project --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --weights)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --gimbal-tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --quat-sign)
                    COMPREPLY=($(compgen -W "positive continuous keep" -- "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__ape)
            opts="-r -d -i -a -s -o -q -h --relation --degrees --input --stamp-unit --max-dt --offset --by-index --interpolate --align --align-first --max-rmse --max-mean --max --output --out --precision --strict --quiet --per-pose --plot --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --relation)
                    COMPREPLY=($(compgen -W "trans angle full rot" -- "${cur}"))
                    return 0
                    ;;
                -r)
                    COMPREPLY=($(compgen -W "trans angle full rot" -- "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --max-dt)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --offset)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --align)
                    COMPREPLY=($(compgen -W "none se3 sim3 origin posyaw" -- "${cur}"))
                    return 0
                    ;;
                --align-first)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max-rmse)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max-mean)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --per-pose)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --plot)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__apply)
            opts="-d -q -i -o -h --vector --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__check)
            opts="-f -d -q -i -o -h --trajectory --max-gap --from --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --max-gap)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --from)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -f)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__compose)
            opts="-f -t -d -q -i -o -j -h --max-dt --offset --by-index --interpolate --from --to --rotation-only --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --gimbal-tolerance --quat-sign --euler-continuity --project --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --threads --piece-bytes --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --max-dt)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --offset)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --from)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -f)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --gimbal-tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --quat-sign)
                    COMPREPLY=($(compgen -W "positive continuous keep" -- "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                --threads)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                -j)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --piece-bytes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__convert)
            opts="-f -t -d -q -i -o -j -h --from --to --rotation-only --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --gimbal-tolerance --quat-sign --euler-continuity --project --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --threads --piece-bytes --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --from)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -f)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --gimbal-tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --quat-sign)
                    COMPREPLY=($(compgen -W "positive continuous keep" -- "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                --threads)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                -j)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --piece-bytes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__diff)
            opts="-f -d -q -i -o -h --max-dt --offset --by-index --interpolate --max-angle --max --max-distance --from --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --max-dt)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --offset)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max-angle)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max-distance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --from)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -f)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__hat)
            opts="-q -i -o -h --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help)
            opts="convert compose invert apply check diff hat slerp mean random align-vectors identify ape rpe align resample help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__align)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__align__subcmd__vectors)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__ape)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__apply)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__check)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__compose)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__convert)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__diff)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__hat)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__help)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__identify)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__invert)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__mean)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__random)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__resample)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__rpe)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__help__subcmd__slerp)
            opts=""
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 3 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__identify)
            opts="-f -d -q -i -o -h --as --tolerance --from --degrees --world --body --axes --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --as)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --from)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -f)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__invert)
            opts="-f -t -d -q -i -o -j -h --from --to --rotation-only --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --gimbal-tolerance --quat-sign --euler-continuity --project --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --threads --piece-bytes --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --from)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -f)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --gimbal-tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --quat-sign)
                    COMPREPLY=($(compgen -W "positive continuous keep" -- "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                --threads)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                -j)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --piece-bytes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__mean)
            opts="-f -t -d -q -i -o -h --weights --spread --from --to --rotation-only --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --gimbal-tolerance --quat-sign --euler-continuity --project --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --weights)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --from)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -f)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --gimbal-tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --quat-sign)
                    COMPREPLY=($(compgen -W "positive continuous keep" -- "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__random)
            opts="-n -t -d -q -i -o -h --count --seed --max-angle --to --rotation-only --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --gimbal-tolerance --quat-sign --euler-continuity --project --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --count)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                -n)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --seed)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max-angle)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --gimbal-tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --quat-sign)
                    COMPREPLY=($(compgen -W "positive continuous keep" -- "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__resample)
            opts="-i -o -q -h --at --rate --input --stamp-unit --output --out --precision --strict --quiet --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --at)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --rate)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__rpe)
            opts="-r -d -i -a -s -o -q -h --relation --degrees --input --stamp-unit --max-dt --offset --by-index --interpolate --align --align-first --max-rmse --max-mean --max --output --out --precision --strict --quiet --per-pose --plot --delta --delta-unit --all-pairs --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --relation)
                    COMPREPLY=($(compgen -W "trans angle full rot" -- "${cur}"))
                    return 0
                    ;;
                -r)
                    COMPREPLY=($(compgen -W "trans angle full rot" -- "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --max-dt)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --offset)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --align)
                    COMPREPLY=($(compgen -W "none se3 sim3 origin posyaw" -- "${cur}"))
                    return 0
                    ;;
                --align-first)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max-rmse)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max-mean)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --max)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --per-pose)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --plot)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delta)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delta-unit)
                    COMPREPLY=($(compgen -W "frames m rad deg" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
        rot__subcmd__slerp)
            opts="-t -d -q -i -o -h --steps --to --rotation-only --seq --scalar-last --degrees --angle-order --passive --tolerance --world --body --axes --gimbal-tolerance --quat-sign --euler-continuity --project --precision --strict --quiet --input --output --format --file --out --columns --key --no-header --delimiter --stamp-unit --keep-input --on-error --help"
            if [[ ${cur} == -* || ${COMP_CWORD} -eq 2 ]] ; then
                COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
                return 0
            fi
            case "${prev}" in
                --steps)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --to)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                -t)
                    COMPREPLY=($(compgen -W "matrix mat dcm quat quaternion q wxyz xyzw axis-angle aa rotvec rv euler ypr rpy pose transform pose34 kitti tq t-euler twist exp-coords angle complex matrix2 mat2 pose2 pose2d pose2-matrix quat-left quat-right all XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --seq)
                    COMPREPLY=($(compgen -W "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ xyx xyz xzx xzy yxy yxz yzx yzy zxy zxz zyx zyz" -- "${cur}"))
                    return 0
                    ;;
                --angle-order)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --world)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --body)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --axes)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --gimbal-tolerance)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --quat-sign)
                    COMPREPLY=($(compgen -W "positive continuous keep" -- "${cur}"))
                    return 0
                    ;;
                --precision)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --input)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -i)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --output)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                -o)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --format)
                    COMPREPLY=($(compgen -W "text csv json tum kitti euroc" -- "${cur}"))
                    return 0
                    ;;
                --file)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --out)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --columns)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --key)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --delimiter)
                    COMPREPLY=($(compgen -f "${cur}"))
                    return 0
                    ;;
                --stamp-unit)
                    COMPREPLY=($(compgen -W "s ns" -- "${cur}"))
                    return 0
                    ;;
                --on-error)
                    COMPREPLY=($(compgen -W "fail skip pass" -- "${cur}"))
                    return 0
                    ;;
                *)
                    COMPREPLY=()
                    ;;
            esac
            COMPREPLY=( $(compgen -W "${opts}" -- "${cur}") )
            return 0
            ;;
    esac
}

if [[ "${BASH_VERSINFO[0]}" -eq 4 && "${BASH_VERSINFO[1]}" -ge 4 || "${BASH_VERSINFO[0]}" -gt 4 ]]; then
    complete -F _rot -o nosort -o bashdefault -o default rot
else
    complete -F _rot -o bashdefault -o default rot
fi
