#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 256
#define WP_NO_CRT
#include "builtin.h"
#include "deterministic.h"

#define builtin_tid1d() wp::linear_tid<wp_linear_tid>(task_index, dim)
#define builtin_tid2d(x, y) wp::tid(x, y, task_index, dim)
#define builtin_tid3d(x, y, z) wp::tid(x, y, z, task_index, dim)
#define builtin_tid4d(x, y, z, w) wp::tid(x, y, z, w, task_index, dim)

#define builtin_block_dim() wp::block_dim()


// avoid namespacing of float type for casting to float type, this is to avoid wp::float(x), which is not valid in C++
#define float(x) cast_float(x)
#define adj_float(x, adj_x, adj_ret) adj_cast_float(x, adj_x, adj_ret)

#define int(x) cast_int(x)
#define adj_int(x, adj_x, adj_ret) adj_cast_int(x, adj_x, adj_ret)


struct Wake_763ebda9
{
    wp::array_t<wp::float64> parked_time;
    wp::array_t<wp::float64> break_time;
    wp::array_t<wp::int32> break_row;
    wp::array_t<wp::float64> failure;
    wp::array_t<wp::float64> work;
    wp::float64 relax_rate;
    wp::float64 inv_spacing;
    wp::float64 threshold;
    wp::float64 critical;
    wp::int32 breakable_row;


    Wake_763ebda9() = default;
    CUDA_CALLABLE Wake_763ebda9(wp::array_t<wp::float64> const& parked_time,
    wp::array_t<wp::float64> const& break_time = {},
    wp::array_t<wp::int32> const& break_row = {},
    wp::array_t<wp::float64> const& failure = {},
    wp::array_t<wp::float64> const& work = {},
    wp::float64 const& relax_rate = {},
    wp::float64 const& inv_spacing = {},
    wp::float64 const& threshold = {},
    wp::float64 const& critical = {},
    wp::int32 const& breakable_row = {})
        : parked_time{parked_time}
        , break_time{break_time}
        , break_row{break_row}
        , failure{failure}
        , work{work}
        , relax_rate{relax_rate}
        , inv_spacing{inv_spacing}
        , threshold{threshold}
        , critical{critical}
        , breakable_row{breakable_row}

    {
    }

    CUDA_CALLABLE Wake_763ebda9& operator += (const Wake_763ebda9& rhs)
    {    relax_rate += rhs.relax_rate;
    inv_spacing += rhs.inv_spacing;
    threshold += rhs.threshold;
    critical += rhs.critical;
    breakable_row += rhs.breakable_row;

        return *this;}

};

static CUDA_CALLABLE void adj_Wake_763ebda9(wp::array_t<wp::float64> const&,
    wp::array_t<wp::float64> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::float64> const&,
    wp::array_t<wp::float64> const&,
    wp::float64 const&,
    wp::float64 const&,
    wp::float64 const&,
    wp::float64 const&,
    wp::int32 const&,
    wp::array_t<wp::float64> & adj_parked_time,
    wp::array_t<wp::float64> & adj_break_time,
    wp::array_t<wp::int32> & adj_break_row,
    wp::array_t<wp::float64> & adj_failure,
    wp::array_t<wp::float64> & adj_work,
    wp::float64 & adj_relax_rate,
    wp::float64 & adj_inv_spacing,
    wp::float64 & adj_threshold,
    wp::float64 & adj_critical,
    wp::int32 & adj_breakable_row,
    Wake_763ebda9 & adj_ret)
{
    adj_parked_time = adj_ret.parked_time;
    adj_break_time = adj_ret.break_time;
    adj_break_row = adj_ret.break_row;
    adj_failure = adj_ret.failure;
    adj_work = adj_ret.work;
    adj_relax_rate += adj_ret.relax_rate;
    adj_inv_spacing += adj_ret.inv_spacing;
    adj_threshold += adj_ret.threshold;
    adj_critical += adj_ret.critical;
    adj_breakable_row += adj_ret.breakable_row;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE Wake_763ebda9 add(const Wake_763ebda9& a, const Wake_763ebda9& b)
{
    return Wake_763ebda9();
}

static CUDA_CALLABLE void adj_atomic_add(Wake_763ebda9* p, Wake_763ebda9 t)
{
    wp::adj_atomic_add(&p->parked_time, t.parked_time);
    wp::adj_atomic_add(&p->break_time, t.break_time);
    wp::adj_atomic_add(&p->break_row, t.break_row);
    wp::adj_atomic_add(&p->failure, t.failure);
    wp::adj_atomic_add(&p->work, t.work);
    wp::adj_atomic_add(&p->relax_rate, t.relax_rate);
    wp::adj_atomic_add(&p->inv_spacing, t.inv_spacing);
    wp::adj_atomic_add(&p->threshold, t.threshold);
    wp::adj_atomic_add(&p->critical, t.critical);
    wp::adj_atomic_add(&p->breakable_row, t.breakable_row);
}




// /work/main/warpcrack/window/wake.py:67
static void flap_march_0(
    wp::array_t<wp::float64> var_work,
    wp::int32 var_r,
    wp::int32 var_n,
    wp::float64 var_drag,
    wp::float64 var_inv_spacing,
    wp::int32 var_rows,
    wp::float64 var_tau_start,
    wp::float64 var_span,
    wp::float64 var_target,
    wp::float64 var_resolution,
    wp::float64 & ret_0,
    wp::int32 & ret_1)
{
    //---------
    // primal vars
    wp::float64 var_0;
    wp::float64 var_1;
    const wp::int32 var_2 = 0;
    const wp::int32 var_3 = 1;
    wp::int32 var_4;
    wp::float64* var_5;
    wp::float64 var_6;
    const wp::int32 var_7 = 3;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::range_t var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 0;
    wp::float64* var_17;
    wp::float64 var_18;
    const wp::int32 var_19 = 3;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::int32 var_23;
    wp::int32 var_24;
    wp::float64 var_25;
    wp::float64 var_26;
    wp::range_t var_27;
    wp::int32 var_28;
    const wp::int32 var_29 = 0;
    wp::float64* var_30;
    wp::float64 var_31;
    const wp::int32 var_32 = 3;
    wp::float64 var_33;
    wp::float64 var_34;
    wp::float64 var_35;
    const wp::int32 var_36 = -1;
    wp::int32 var_37;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    const wp::int32 var_40 = 1;
    wp::range_t var_41;
    wp::int32 var_42;
    const wp::int32 var_43 = 0;
    bool var_44;
    wp::int32 var_45;
    const wp::int32 var_46 = 1;
    wp::int32 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    wp::range_t var_51;
    wp::int32 var_52;
    wp::float64* var_53;
    wp::float64 var_54;
    const wp::int32 var_55 = 3;
    wp::float64 var_56;
    wp::float64 var_57;
    bool var_58;
    wp::float64* var_59;
    wp::float64 var_60;
    const wp::int32 var_61 = 3;
    wp::float64 var_62;
    wp::float64 var_63;
    wp::float64* var_64;
    wp::float64 var_65;
    const wp::int32 var_66 = 3;
    wp::float64 var_67;
    wp::float64 var_68;
    wp::float64 var_69;
    bool var_70;
    wp::int32 var_71;
    wp::int32 var_72;
    wp::int32 var_73;
    wp::int32 var_74;
    const wp::int32 var_75 = 0;
    bool var_76;
    bool var_77;
    const wp::float32 var_78 = INFINITY;
    const wp::float32 var_79 = INFINITY;
    wp::float64 var_80;
    const wp::int32 var_81 = -1;
    wp::float64 var_82;
    wp::range_t var_83;
    wp::int32 var_84;
    wp::float64* var_85;
    wp::float64 var_86;
    const wp::int32 var_87 = 3;
    wp::float64 var_88;
    wp::float64 var_89;
    wp::float64 var_90;
    wp::float64 var_91;
    bool var_92;
    wp::float64 var_93;
    wp::float64 var_94;
    wp::float64 var_95;
    wp::float64 var_96;
    wp::float64 var_97;
    wp::float64 var_98;
    wp::int32 var_99;
    const wp::int32 var_100 = 1;
    //---------
    // forward
    // def flap_march(work: wp.array3d(dtype=wp.float64), r: int, n: int, drag: wp.float64, inv_spacing: wp.float64,       <L 68>
    // tau0 = tau_start                                                                       <L 73>
    var_0 = wp::copy(var_tau_start);
    // w = wp.min(wp.float64(1.0) / work[r, 0, n - 1], span - tau_start)  # the fastest mode's time, 1 / mu_max       <L 74>
    var_1 = 1.0;
    var_4 = wp::sub(var_n, var_3);
    var_5 = wp::address(var_work, var_r, var_2, var_4);
    var_8 = wp::load(var_5, var_work, var_7);
    var_6 = wp::div(var_1, var_8);
    var_9 = wp::sub(var_span, var_tau_start);
    var_10 = wp::min(var_6, var_9);
    // e0 = rows                                                                              <L 75>
    var_11 = wp::copy(var_rows);
    // e1 = rows + 1                                                                          <L 76>
    var_13 = wp::add(var_rows, var_12);
    // for m in range(n):                                                                     <L 77>
    var_14 = wp::range(var_n);
    start_for_0:;
        if (iter_cmp(var_14) == 0) goto end_for_0;
        var_15 = wp::iter_next(var_14);
        // work[r, e0, m] = wp.exp(-work[r, 0, m] * tau0)                                     <L 78>
        var_17 = wp::address(var_work, var_r, var_16, var_15);
        var_20 = wp::load(var_17, var_work, var_19);
        var_18 = wp::neg(var_20);
        var_21 = wp::mul(var_18, var_0);
        var_22 = wp::exp(var_21);
        wp::array_store(var_work, var_r, var_11, var_15, var_22);
        goto start_for_0;
    end_for_0:;
    // for _ in range(WIDEST_MARCH):                                                          <L 79>
    var_23 = 0;
    start_for_2:;
        if (var_23 >= 65536) goto end_for_2;
        var_24 = var_23;
        var_23 += 1;
        // tau1 = wp.min(tau0 + w, span)                                                      <L 80>
        var_25 = wp::add(var_0, var_10);
        var_26 = wp::min(var_25, var_span);
        // for m in range(n):                                                                 <L 81>
        var_27 = wp::range(var_n);
        start_for_4:;
            if (iter_cmp(var_27) == 0) goto end_for_4;
            var_28 = wp::iter_next(var_27);
            // work[r, e1, m] = wp.exp(-work[r, 0, m] * tau1)                                 <L 82>
            var_30 = wp::address(var_work, var_r, var_29, var_28);
            var_33 = wp::load(var_30, var_work, var_32);
            var_31 = wp::neg(var_33);
            var_34 = wp::mul(var_31, var_26);
            var_35 = wp::exp(var_34);
            wp::array_store(var_work, var_r, var_13, var_28, var_35);
            goto start_for_4;
        end_for_4:;
        // hit = int(-1)                                                                      <L 83>
        var_37 = wp::int(var_36);
        // for p in range(1, n + 1):                                                          <L 84>
        var_39 = wp::add(var_n, var_38);
        var_41 = wp::range(var_40, var_39);
        start_for_6:;
            if (iter_cmp(var_41) == 0) goto end_for_6;
            var_42 = wp::iter_next(var_41);
            // if hit < 0:                                                                    <L 85>
            var_44 = (var_37 < var_43);
            if (var_44) {
                // bound = drag * wp.float64(n - p + 1) * inv_spacing                         <L 86>
                var_45 = wp::sub(var_n, var_42);
                var_47 = wp::add(var_45, var_46);
                var_48 = wp::float64(var_47);
                var_49 = wp::mul(var_drag, var_48);
                var_50 = wp::mul(var_49, var_inv_spacing);
                // for m in range(n):                                                         <L 87>
                var_51 = wp::range(var_n);
                start_for_8:;
                    if (iter_cmp(var_51) == 0) goto end_for_8;
                    var_52 = wp::iter_next(var_51);
                    // g = work[r, p, m]                                                      <L 88>
                    var_53 = wp::address(var_work, var_r, var_42, var_52);
                    var_56 = wp::load(var_53, var_work, var_55);
                    var_54 = wp::copy(var_56);
                    // if g > wp.float64(0.0):                                                <L 89>
                    var_57 = 0.0;
                    var_58 = (var_54 > var_57);
                    if (var_58) {
                        // bound += g * work[r, e0, m]                                        <L 90>
                        var_59 = wp::address(var_work, var_r, var_11, var_52);
                        var_62 = wp::load(var_59, var_work, var_61);
                        var_60 = wp::mul(var_54, var_62);
                        var_63 = wp::add(var_50, var_60);
                    }
                    else {
                        // bound += g * work[r, e1, m]                                        <L 92>
                        var_64 = wp::address(var_work, var_r, var_13, var_52);
                        var_67 = wp::load(var_64, var_work, var_66);
                        var_65 = wp::mul(var_54, var_67);
                        var_68 = wp::add(var_50, var_65);
                    }
                    var_69 = wp::where(var_58, var_63, var_68);
                    wp::assign(var_50, var_69);
                    goto start_for_8;
                end_for_8:;
                // if bound >= target:                                                        <L 93>
                var_70 = (var_50 >= var_target);
                if (var_70) {
                    // hit = p                                                                <L 94>
                    var_71 = wp::copy(var_42);
                }
                var_72 = wp::where(var_70, var_71, var_37);
            }
            var_73 = wp::where(var_44, var_52, var_28);
            var_74 = wp::where(var_44, var_72, var_37);
            wp::assign(var_28, var_73);
            wp::assign(var_37, var_74);
            goto start_for_6;
        end_for_6:;
        // if hit < 0:                                                                        <L 95>
        var_76 = (var_37 < var_75);
        if (var_76) {
            // if tau1 >= span:                                                               <L 96>
            var_77 = (var_26 >= var_span);
            if (var_77) {
                // return wp.float64(wp.inf), -1                                              <L 97>
                var_80 = INFINITY;
                ret_0 = var_80;
                ret_1 = var_81;
                return;
            }
            // tau0 = tau1                                                                    <L 98>
            var_82 = wp::copy(var_26);
            // for m in range(n):                                                             <L 99>
            var_83 = wp::range(var_n);
            start_for_11:;
                if (iter_cmp(var_83) == 0) goto end_for_11;
                var_84 = wp::iter_next(var_83);
                // work[r, e0, m] = work[r, e1, m]                                            <L 100>
                var_85 = wp::address(var_work, var_r, var_13, var_84);
                var_88 = wp::load(var_85, var_work, var_87);
                var_86 = wp::copy(var_88);
                wp::array_store(var_work, var_r, var_11, var_84, var_86);
                goto start_for_11;
            end_for_11:;
            // w = wp.float64(2.0) * w                                                        <L 101>
            var_89 = 2.0;
            var_90 = wp::mul(var_89, var_10);
        }
        else {
            // elif tau1 - tau0 <= resolution:                                                <L 102>
            var_91 = wp::sub(var_26, var_0);
            var_92 = (var_91 <= var_resolution);
            if (var_92) {
                // return tau1, hit                                                           <L 103>
                ret_0 = var_26;
                ret_1 = var_37;
                return;
            }
            else {
                // w = wp.float64(0.5) * (tau1 - tau0)                                        <L 105>
                var_93 = 0.5;
                var_94 = wp::sub(var_26, var_0);
                var_95 = wp::mul(var_93, var_94);
            }
            var_96 = wp::where(var_92, var_10, var_95);
        }
        var_97 = wp::where(var_76, var_82, var_0);
        var_98 = wp::where(var_76, var_90, var_96);
        var_99 = wp::where(var_76, var_84, var_28);
        wp::assign(var_0, var_97);
        wp::assign(var_10, var_98);
        wp::assign(var_15, var_99);
        goto start_for_2;
    end_for_2:;
    // return tau0, 1  # not reached: the march ends long before its guard                    <L 106>
    ret_0 = var_0;
    ret_1 = var_100;
    return;
}


// /work/main/warpcrack/window/wake.py:109
static void flap_first_break_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float64> var_work,
    wp::int32 var_r,
    wp::int32 var_i,
    wp::float64 var_t0,
    wp::float64 var_t_end,
    wp::float64 var_top_offset,
    wp::float64 var_top_speed,
    wp::float64 var_relax_rate,
    wp::float64 var_inv_spacing,
    wp::float64 var_threshold,
    wp::float64 var_critical,
    wp::int32 var_breakable_row,
    wp::float64 & ret_0,
    wp::float64 & ret_1,
    wp::int32 & ret_2)
{
    //---------
    // primal vars
    wp::shape_t* var_0;
    const wp::int32 var_1 = 2;
    wp::int32 var_2;
    wp::shape_t var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    const wp::float32 var_6 = INFINITY;
    const wp::float32 var_7 = INFINITY;
    wp::float64 var_8;
    bool var_9;
    wp::float64 var_10;
    bool var_11;
    const wp::int32 var_12 = 0;
    bool var_13;
    const wp::int32 var_14 = -1;
    const wp::int32 var_15 = 1;
    wp::int32 var_16;
    bool var_17;
    const wp::int32 var_18 = 0;
    bool var_19;
    wp::uint8* var_20;
    const wp::uint8 var_21 = 1;
    wp::uint8 var_22;
    const wp::int32 var_23 = 3;
    wp::uint8 var_24;
    const wp::int32 var_25 = 0;
    wp::uint8 var_26;
    bool var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    const wp::int32 var_30 = 1;
    wp::int32 var_31;
    wp::int32 var_32;
    bool var_33;
    const wp::int32 var_34 = 0;
    bool var_35;
    const wp::int32 var_36 = 1;
    bool var_37;
    const wp::int32 var_38 = -1;
    wp::float64 var_39;
    const wp::int32 var_40 = 2;
    wp::int32 var_41;
    const wp::int32 var_42 = 1;
    wp::int32 var_43;
    wp::float64 var_44;
    wp::float64 var_45;
    wp::float64 var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    wp::range_t var_51;
    wp::int32 var_52;
    const wp::int32 var_53 = 2;
    wp::int32 var_54;
    const wp::int32 var_55 = 1;
    wp::int32 var_56;
    wp::float64 var_57;
    wp::float64 var_58;
    wp::float64 var_59;
    wp::float64 var_60;
    const wp::int32 var_61 = 1;
    wp::int32 var_62;
    const wp::int32 var_63 = 1;
    wp::range_t var_64;
    wp::int32 var_65;
    wp::int32 var_66;
    wp::float64 var_67;
    const wp::int32 var_68 = 1;
    wp::int32 var_69;
    wp::int32 var_70;
    wp::float64 var_71;
    wp::float64 var_72;
    wp::float64 var_73;
    wp::float64 var_74;
    wp::float64 var_75;
    wp::float64 var_76;
    wp::float64 var_77;
    wp::float64 var_78;
    const wp::int32 var_79 = 0;
    wp::int32 var_80;
    wp::float32* var_81;
    wp::float64 var_82;
    const wp::int32 var_83 = 4;
    wp::float32 var_84;
    wp::float64 var_85;
    wp::float64 var_86;
    wp::float64 var_87;
    wp::float64 var_88;
    wp::float64 var_89;
    wp::float64 var_90;
    wp::float64 var_91;
    wp::float64 var_92;
    wp::float64 var_93;
    wp::float64 var_94;
    wp::float64 var_95;
    wp::float64 var_96;
    wp::float64 var_97;
    wp::float64 var_98;
    const wp::int32 var_99 = 0;
    const wp::int32 var_100 = 1;
    wp::int32 var_101;
    const wp::int32 var_102 = 1;
    wp::range_t var_103;
    wp::int32 var_104;
    wp::float64 var_105;
    wp::float64 var_106;
    wp::float64 var_107;
    wp::float64 var_108;
    const wp::int32 var_109 = 1;
    wp::int32 var_110;
    wp::float64 var_111;
    wp::float64 var_112;
    wp::float64 var_113;
    wp::float64 var_114;
    wp::float64 var_115;
    wp::float64 var_116;
    const bool var_117 = false;
    bool var_118;
    const wp::int32 var_119 = 1;
    wp::int32 var_120;
    const wp::int32 var_121 = 1;
    wp::range_t var_122;
    wp::int32 var_123;
    wp::int32 var_124;
    const wp::int32 var_125 = 1;
    wp::int32 var_126;
    wp::float64 var_127;
    wp::float64 var_128;
    wp::float64 var_129;
    wp::range_t var_130;
    wp::int32 var_131;
    wp::float64* var_132;
    wp::float64 var_133;
    wp::float64 var_134;
    const wp::int32 var_135 = 3;
    wp::float64 var_136;
    wp::float64 var_137;
    bool var_138;
    const bool var_139 = true;
    bool var_140;
    wp::float64 var_141;
    bool var_142;
    bool var_143;
    wp::float64 var_144;
    bool var_145;
    const wp::int32 var_146 = -1;
    wp::float64 var_147;
    wp::float64 var_148;
    wp::float64 var_149;
    wp::float64 var_150;
    wp::float64 var_151;
    wp::float64 var_152;
    wp::float64 var_153;
    wp::float64 var_154;
    wp::float64 var_155;
    wp::int32 var_156;
    const wp::int32 var_157 = 0;
    bool var_158;
    const wp::int32 var_159 = -1;
    wp::float64 var_160;
    wp::int32 var_161;
    wp::float64 var_162;
    const wp::int32 var_163 = 0;
    bool var_164;
    wp::float64 var_165;
    wp::float64 var_166;
    wp::float64 var_167;
    wp::int32 var_168;
    //---------
    // forward
    // def flap_first_break(                                                                  <L 110>
    // rows = state.shape[2]                                                                  <L 135>
    var_0 = &(var_state.shape);
    var_3 = wp::load(var_0);
    var_2 = wp::extract(var_3, var_1);
    // top_row = rows - 1                                                                     <L 136>
    var_5 = wp::sub(var_2, var_4);
    // none_time = wp.float64(wp.inf)                                                         <L 137>
    var_8 = INFINITY;
    // if top_speed == wp.float64(0.0) or breakable_row >= 0:                                 <L 138>
    var_10 = 0.0;
    var_11 = (var_top_speed == var_10);
    var_9 = var_11;
    if (!var_9) {
        var_13 = (var_breakable_row >= var_12);
        var_9 = var_9 || var_13;
    }
    if (var_9) {
        // return none_time, none_time, -1  # a fixed grip relaxes the wake; crack-layer scope: no flap spring breaks       <L 139>
        ret_0 = var_8;
        ret_1 = var_8;
        ret_2 = var_14;
        return;
    }
    // c = top_row - 1  # the highest broken vertical spring: the flap is the free beads above it       <L 140>
    var_16 = wp::sub(var_5, var_15);
    // while c >= 0 and (bonds[r, c, i] & BOND_UP) != wp.uint8(0):                            <L 141>
    start_while_1:;
    var_19 = (var_16 >= var_18);
    var_17 = var_19;
    if (var_17) {
        var_20 = wp::address(var_bonds, var_r, var_16, var_i);
        var_24 = wp::load(var_20, var_bonds, var_23);
        var_22 = wp::bit_and(var_24, var_21);
        var_26 = wp::uint8(var_25);
        var_27 = (var_22 != var_26);
        var_17 = var_17 && var_27;
    }
    if ((var_17) == false) goto end_while_1;
        // c -= 1                                                                             <L 142>
        var_29 = wp::sub(var_16, var_28);
        wp::assign(var_16, var_29);
    goto start_while_1;
    end_while_1:;
    // n = top_row - 1 - c                                                                    <L 143>
    var_31 = wp::sub(var_5, var_30);
    var_32 = wp::sub(var_31, var_16);
    // if c < 0 or n < 1:                                                                     <L 144>
    var_35 = (var_16 < var_34);
    var_33 = var_35;
    if (!var_33) {
        var_37 = (var_32 < var_36);
        var_33 = var_33 || var_37;
    }
    if (var_33) {
        // return none_time, none_time, -1                                                    <L 145>
        ret_0 = var_8;
        ret_1 = var_8;
        ret_2 = var_38;
        return;
    }
    // pi = wp.float64(3.141592653589793)                                                     <L 146>
    var_39 = 3.141592653589793;
    // width = wp.float64(2 * n + 1)                                                          <L 147>
    var_41 = wp::mul(var_40, var_32);
    var_43 = wp::add(var_41, var_42);
    var_44 = wp::float64(var_43);
    // norm = wp.sqrt(wp.float64(4.0) / width)                                                <L 148>
    var_45 = 4.0;
    var_46 = wp::div(var_45, var_44);
    var_47 = wp::sqrt(var_46);
    // top_now = top_offset + top_speed * t0                                                  <L 149>
    var_48 = wp::mul(var_top_speed, var_t0);
    var_49 = wp::add(var_top_offset, var_48);
    // drag = top_speed / relax_rate  # length: the lag of one bead's friction in the steady drag       <L 150>
    var_50 = wp::div(var_top_speed, var_relax_rate);
    // for m in range(n):                                                                     <L 151>
    var_51 = wp::range(var_32);
    start_for_4:;
        if (iter_cmp(var_51) == 0) goto end_for_4;
        var_52 = wp::iter_next(var_51);
        // theta = wp.float64(2 * m + 1) * pi / width                                         <L 152>
        var_54 = wp::mul(var_53, var_52);
        var_56 = wp::add(var_54, var_55);
        var_57 = wp::float64(var_56);
        var_58 = wp::mul(var_57, var_39);
        var_59 = wp::div(var_58, var_44);
        // amplitude = wp.float64(0.0)                                                        <L 153>
        var_60 = 0.0;
        // for p in range(1, n + 1):                                                          <L 154>
        var_62 = wp::add(var_32, var_61);
        var_64 = wp::range(var_63, var_62);
        start_for_6:;
            if (iter_cmp(var_64) == 0) goto end_for_6;
            var_65 = wp::iter_next(var_64);
            // below = wp.float64(n - p)  # beads of the flap below bead p                    <L 155>
            var_66 = wp::sub(var_32, var_65);
            var_67 = wp::float64(var_66);
            // steady = drag * (wp.float64(n * (n + 1)) - below * (below + wp.float64(1.0))) * wp.float64(0.5)       <L 156>
            var_69 = wp::add(var_32, var_68);
            var_70 = wp::mul(var_32, var_69);
            var_71 = wp::float64(var_70);
            var_72 = 1.0;
            var_73 = wp::add(var_67, var_72);
            var_74 = wp::mul(var_67, var_73);
            var_75 = wp::sub(var_71, var_74);
            var_76 = wp::mul(var_50, var_75);
            var_77 = 0.5;
            var_78 = wp::mul(var_76, var_77);
            // y = top_now - wp.float64(state[0, r, top_row - p, i])                          <L 157>
            var_80 = wp::sub(var_5, var_65);
            var_81 = wp::address(var_state, var_79, var_r, var_80, var_i);
            var_84 = wp::load(var_81, var_state, var_83);
            var_82 = wp::float64(var_84);
            var_85 = wp::sub(var_49, var_82);
            // amplitude += wp.sin(theta * wp.float64(p)) * (y - steady)                      <L 158>
            var_86 = wp::float64(var_65);
            var_87 = wp::mul(var_59, var_86);
            var_88 = wp::sin(var_87);
            var_89 = wp::sub(var_85, var_78);
            var_90 = wp::mul(var_88, var_89);
            var_91 = wp::add(var_60, var_90);
            wp::assign(var_60, var_91);
            goto start_for_6;
        end_for_6:;
        // amplitude *= norm                                                                  <L 159>
        var_92 = wp::mul(var_60, var_47);
        // work[r, 0, m] = relax_rate * (wp.float64(2.0) - wp.float64(2.0) * wp.cos(theta))       <L 160>
        var_93 = 2.0;
        var_94 = 2.0;
        var_95 = wp::cos(var_59);
        var_96 = wp::mul(var_94, var_95);
        var_97 = wp::sub(var_93, var_96);
        var_98 = wp::mul(var_relax_rate, var_97);
        wp::array_store(var_work, var_r, var_99, var_52, var_98);
        // for p in range(1, n + 1):                                                          <L 161>
        var_101 = wp::add(var_32, var_100);
        var_103 = wp::range(var_102, var_101);
        start_for_8:;
            if (iter_cmp(var_103) == 0) goto end_for_8;
            var_104 = wp::iter_next(var_103);
            // work[r, p, m] = norm * amplitude * (wp.sin(theta * wp.float64(p)) - wp.sin(theta * wp.float64(p - 1))) \       <L 162>
            var_105 = wp::mul(var_47, var_92);
            var_106 = wp::float64(var_104);
            var_107 = wp::mul(var_59, var_106);
            var_108 = wp::sin(var_107);
            var_110 = wp::sub(var_104, var_109);
            var_111 = wp::float64(var_110);
            var_112 = wp::mul(var_59, var_111);
            var_113 = wp::sin(var_112);
            var_114 = wp::sub(var_108, var_113);
            var_115 = wp::mul(var_105, var_114);
            // * inv_spacing                                                                  <L 163>
            var_116 = wp::mul(var_115, var_inv_spacing);
            // work[r, p, m] = norm * amplitude * (wp.sin(theta * wp.float64(p)) - wp.sin(theta * wp.float64(p - 1))) \       <L 162>
            wp::array_store(var_work, var_r, var_104, var_52, var_116);
            goto start_for_8;
        end_for_8:;
        goto start_for_4;
    end_for_4:;
    // reachable = bool(False)                                                                <L 165>
    var_118 = bool(var_117);
    // for p in range(1, n + 1):                                                              <L 166>
    var_120 = wp::add(var_32, var_119);
    var_122 = wp::range(var_121, var_120);
    start_for_10:;
        if (iter_cmp(var_122) == 0) goto end_for_10;
        var_123 = wp::iter_next(var_122);
        // bound = drag * wp.float64(n - p + 1) * inv_spacing                                 <L 167>
        var_124 = wp::sub(var_32, var_123);
        var_126 = wp::add(var_124, var_125);
        var_127 = wp::float64(var_126);
        var_128 = wp::mul(var_50, var_127);
        var_129 = wp::mul(var_128, var_inv_spacing);
        // for m in range(n):                                                                 <L 168>
        var_130 = wp::range(var_32);
        start_for_12:;
            if (iter_cmp(var_130) == 0) goto end_for_12;
            var_131 = wp::iter_next(var_130);
            // bound += wp.max(work[r, p, m], wp.float64(0.0))                                <L 169>
            var_132 = wp::address(var_work, var_r, var_123, var_131);
            var_133 = 0.0;
            var_136 = wp::load(var_132, var_work, var_135);
            var_134 = wp::max(var_136, var_133);
            var_137 = wp::add(var_129, var_134);
            wp::assign(var_129, var_137);
            goto start_for_12;
        end_for_12:;
        // if bound >= threshold:                                                             <L 170>
        var_138 = (var_129 >= var_threshold);
        if (var_138) {
            // reachable = True                                                               <L 171>
        }
        var_140 = wp::where(var_138, var_139, var_118);
        wp::assign(var_52, var_131);
        wp::assign(var_118, var_140);
        goto start_for_10;
    end_for_10:;
    // span = t_end - t0                                                                      <L 172>
    var_141 = wp::sub(var_t_end, var_t0);
    // if not reachable or span <= wp.float64(0.0):                                           <L 173>
    var_143 = wp::unot(var_118);
    var_142 = var_143;
    if (!var_142) {
        var_144 = 0.0;
        var_145 = (var_141 <= var_144);
        var_142 = var_142 || var_145;
    }
    if (var_142) {
        // return none_time, none_time, -1                                                    <L 174>
        ret_0 = var_8;
        ret_1 = var_8;
        ret_2 = var_146;
        return;
    }
    // resolution = wp.float64(1e-10) * (wp.abs(t0) + span) + wp.float64(1e-12) / relax_rate       <L 175>
    var_147 = 1e-10;
    var_148 = wp::abs(var_t0);
    var_149 = wp::add(var_148, var_141);
    var_150 = wp::mul(var_147, var_149);
    var_151 = 1e-12;
    var_152 = wp::div(var_151, var_relax_rate);
    var_153 = wp::add(var_150, var_152);
    // tau_threshold, p = flap_march(work, r, n, drag, inv_spacing, rows, wp.float64(0.0), span, threshold, resolution)       <L 176>
    var_154 = 0.0;
    flap_march_0(var_work, var_r, var_32, var_50, var_inv_spacing, var_2, var_154, var_141, var_threshold, var_153, var_155, var_156);
    // if p < 0:                                                                              <L 177>
    var_158 = (var_156 < var_157);
    if (var_158) {
        // return none_time, none_time, -1                                                    <L 178>
        ret_0 = var_8;
        ret_1 = var_8;
        ret_2 = var_159;
        return;
    }
    // tau_critical, q = flap_march(work, r, n, drag, inv_spacing, rows, tau_threshold, span, critical, resolution)       <L 179>
    flap_march_0(var_work, var_r, var_32, var_50, var_inv_spacing, var_2, var_155, var_141, var_critical, var_153, var_160, var_161);
    // t_critical = none_time                                                                 <L 180>
    var_162 = wp::copy(var_8);
    // if q > 0:                                                                              <L 181>
    var_164 = (var_161 > var_163);
    if (var_164) {
        // t_critical = t0 + tau_critical                                                     <L 182>
        var_165 = wp::add(var_t0, var_160);
    }
    var_166 = wp::where(var_164, var_165, var_162);
    // return t0 + tau_threshold, t_critical, top_row - p  # spring p joins rows top - p and top - p + 1       <L 183>
    var_167 = wp::add(var_t0, var_155);
    var_168 = wp::sub(var_5, var_156);
    ret_0 = var_167;
    ret_1 = var_166;
    ret_2 = var_168;
    return;
}


// /work/main/warpcrack/window/wake.py:186
static void examine_parked_column_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::int32 var_i,
    wp::float64 var_t0,
    wp::float64 var_t_end,
    wp::float64 var_top_offset,
    wp::float64 var_top_speed)
{
    //---------
    // primal vars
    wp::array_t<wp::float64>* var_0;
    wp::float64* var_1;
    wp::float64* var_2;
    wp::float64* var_3;
    wp::float64* var_4;
    wp::int32* var_5;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::int32 var_8;
    wp::array_t<wp::float64> var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    wp::int32 var_14;
    wp::array_t<wp::float64>* var_15;
    wp::array_t<wp::float64> var_16;
    wp::array_t<wp::int32>* var_17;
    wp::array_t<wp::int32> var_18;
    wp::array_t<wp::float64>* var_19;
    wp::array_t<wp::float64> var_20;
    wp::float64* var_21;
    bool var_22;
    const wp::int32 var_23 = 1;
    wp::float64 var_24;
    wp::array_t<wp::float64>* var_25;
    wp::array_t<wp::float64> var_26;
    //---------
    // forward
    // def examine_parked_column(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8), wake: Wake, r: int,       <L 187>
    // t_break, t_land, row = flap_first_break(state, bonds, wake.work, r, i, t0, t_end, top_offset, top_speed,       <L 191>
    var_0 = &((var_wake).work);
    // wake.relax_rate, wake.inv_spacing, wake.threshold, wake.critical,                      <L 192>
    var_1 = &((var_wake).relax_rate);
    var_2 = &((var_wake).inv_spacing);
    var_3 = &((var_wake).threshold);
    var_4 = &((var_wake).critical);
    // wake.breakable_row)                                                                    <L 193>
    var_5 = &((var_wake).breakable_row);
    var_9 = wp::load(var_0);
    var_10 = wp::load(var_1);
    var_11 = wp::load(var_2);
    var_12 = wp::load(var_3);
    var_13 = wp::load(var_4);
    var_14 = wp::load(var_5);
    flap_first_break_0(var_state, var_bonds, var_9, var_r, var_i, var_t0, var_t_end, var_top_offset, var_top_speed, var_10, var_11, var_12, var_13, var_14, var_6, var_7, var_8);
    // wake.break_time[r, i] = t_break                                                        <L 194>
    var_15 = &((var_wake).break_time);
    var_16 = wp::load(var_15);
    wp::array_store(var_16, var_r, var_i, var_6);
    // wake.break_row[r, i] = row                                                             <L 195>
    var_17 = &((var_wake).break_row);
    var_18 = wp::load(var_17);
    wp::array_store(var_18, var_r, var_i, var_8);
    // if t_land < wake.failure[r]:                                                           <L 196>
    var_19 = &((var_wake).failure);
    var_20 = wp::load(var_19);
    var_21 = wp::address(var_20, var_r);
    var_24 = wp::load(var_21, var_20, var_23);
    var_22 = (var_7 < var_24);
    if (var_22) {
        // wake.failure[r] = t_land                                                           <L 197>
        var_25 = &((var_wake).failure);
        var_26 = wp::load(var_25);
        wp::array_store(var_26, var_r, var_7);
    }
}


// /work/main/warpcrack/window/wake.py:67
static void adj_flap_march_0(
    wp::array_t<wp::float64> var_work,
    wp::int32 var_r,
    wp::int32 var_n,
    wp::float64 var_drag,
    wp::float64 var_inv_spacing,
    wp::int32 var_rows,
    wp::float64 var_tau_start,
    wp::float64 var_span,
    wp::float64 var_target,
    wp::float64 var_resolution,
    wp::float64 & ret_0,
    wp::int32 & ret_1,
    wp::array_t<wp::float64> & adj_work,
    wp::int32 & adj_r,
    wp::int32 & adj_n,
    wp::float64 & adj_drag,
    wp::float64 & adj_inv_spacing,
    wp::int32 & adj_rows,
    wp::float64 & adj_tau_start,
    wp::float64 & adj_span,
    wp::float64 & adj_target,
    wp::float64 & adj_resolution,
    wp::float64 & adj_ret_0,
    wp::int32 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/wake.py:109
static void adj_flap_first_break_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float64> var_work,
    wp::int32 var_r,
    wp::int32 var_i,
    wp::float64 var_t0,
    wp::float64 var_t_end,
    wp::float64 var_top_offset,
    wp::float64 var_top_speed,
    wp::float64 var_relax_rate,
    wp::float64 var_inv_spacing,
    wp::float64 var_threshold,
    wp::float64 var_critical,
    wp::int32 var_breakable_row,
    wp::float64 & ret_0,
    wp::float64 & ret_1,
    wp::int32 & ret_2,
    wp::array_t<wp::float32> & adj_state,
    wp::array_t<wp::uint8> & adj_bonds,
    wp::array_t<wp::float64> & adj_work,
    wp::int32 & adj_r,
    wp::int32 & adj_i,
    wp::float64 & adj_t0,
    wp::float64 & adj_t_end,
    wp::float64 & adj_top_offset,
    wp::float64 & adj_top_speed,
    wp::float64 & adj_relax_rate,
    wp::float64 & adj_inv_spacing,
    wp::float64 & adj_threshold,
    wp::float64 & adj_critical,
    wp::int32 & adj_breakable_row,
    wp::float64 & adj_ret_0,
    wp::float64 & adj_ret_1,
    wp::int32 & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/wake.py:186
static void adj_examine_parked_column_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::int32 var_i,
    wp::float64 var_t0,
    wp::float64 var_t_end,
    wp::float64 var_top_offset,
    wp::float64 var_top_speed,
    wp::array_t<wp::float32> & adj_state,
    wp::array_t<wp::uint8> & adj_bonds,
    Wake_763ebda9 & adj_wake,
    wp::int32 & adj_r,
    wp::int32 & adj_i,
    wp::float64 & adj_t0,
    wp::float64 & adj_t_end,
    wp::float64 & adj_top_offset,
    wp::float64 & adj_top_speed)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args_examine_initial_wake_b069d6ad {
    wp::array_t<wp::float32> state;
    wp::array_t<wp::uint8> bonds;
    Wake_763ebda9 wake;
    wp::array_t<wp::float64> stop_time;
    wp::array_t<wp::float64> top_offset;
    wp::array_t<wp::float64> top_speed;
};


template <bool wp_linear_contiguous>
static void examine_initial_wake_b069d6ad_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_examine_initial_wake_b069d6ad *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_state = _wp_args->state;
    wp::array_t<wp::uint8> var_bonds = _wp_args->bonds;
    Wake_763ebda9 var_wake = _wp_args->wake;
    wp::array_t<wp::float64> var_stop_time = _wp_args->stop_time;
    wp::array_t<wp::float64> var_top_offset = _wp_args->top_offset;
    wp::array_t<wp::float64> var_top_speed = _wp_args->top_speed;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::array_t<wp::float64>* var_1;
    wp::shape_t* var_2;
    const wp::int32 var_3 = 1;
    wp::int32 var_4;
    wp::shape_t var_5;
    wp::range_t var_6;
    wp::int32 var_7;
    wp::array_t<wp::float64>* var_8;
    wp::array_t<wp::float64> var_9;
    wp::float64* var_10;
    wp::float64 var_11;
    const wp::int32 var_12 = 2;
    wp::float64 var_13;
    bool var_14;
    bool var_15;
    wp::array_t<wp::float64>* var_16;
    wp::array_t<wp::float64> var_17;
    wp::float64* var_18;
    bool var_19;
    const wp::int32 var_20 = 2;
    wp::float64 var_21;
    bool var_22;
    wp::float64* var_23;
    wp::float64* var_24;
    wp::float64* var_25;
    const wp::int32 var_26 = 1;
    wp::float64 var_27;
    const wp::int32 var_28 = 1;
    wp::float64 var_29;
    const wp::int32 var_30 = 1;
    wp::float64 var_31;
    //---------
    // forward
    // def examine_initial_wake(                                                              <L 201>
    // r = wp.tid()                                                                           <L 211>
    var_0 = builtin_tid1d();
    // for i in range(wake.parked_time.shape[1]):                                             <L 212>
    var_1 = &((var_wake).parked_time);
    var_2 = &(var_1->shape);
    var_5 = wp::load(var_2);
    var_4 = wp::extract(var_5, var_3);
    var_6 = wp::range(var_4);
    start_for_0:;
        if (iter_cmp(var_6) == 0) goto end_for_0;
        var_7 = wp::iter_next(var_6);
        // t0 = wake.parked_time[r, i]                                                        <L 213>
        var_8 = &((var_wake).parked_time);
        var_9 = wp::load(var_8);
        var_10 = wp::address(var_9, var_0, var_7);
        var_13 = wp::load(var_10, var_9, var_12);
        var_11 = wp::copy(var_13);
        // if wp.isnan(t0) or not wp.isnan(wake.break_time[r, i]):                            <L 214>
        var_15 = wp::isnan(var_11);
        var_14 = var_15;
        if (!var_14) {
            var_16 = &((var_wake).break_time);
            var_17 = wp::load(var_16);
            var_18 = wp::address(var_17, var_0, var_7);
            var_21 = wp::load(var_18, var_17, var_20);
            var_19 = wp::isnan(var_21);
            var_22 = wp::unot(var_19);
            var_14 = var_14 || var_22;
        }
        if (var_14) {
            // continue                                                                       <L 215>
            goto start_for_0;
        }
        // examine_parked_column(state, bonds, wake, r, i, t0, stop_time[r], top_offset[r], top_speed[r])       <L 216>
        var_23 = wp::address(var_stop_time, var_0);
        var_24 = wp::address(var_top_offset, var_0);
        var_25 = wp::address(var_top_speed, var_0);
        var_27 = wp::load(var_23, var_stop_time, var_26);
        var_29 = wp::load(var_24, var_top_offset, var_28);
        var_31 = wp::load(var_25, var_top_speed, var_30);
        examine_parked_column_0(var_state, var_bonds, var_wake, var_0, var_7, var_11, var_27, var_29, var_31);
        goto start_for_0;
    end_for_0:;
}



struct examine_initial_wake_b069d6ad_cpu_block_payload_forward
{
    wp_args_examine_initial_wake_b069d6ad* args;
    wp::tile_shared_storage_t* tile_mem;
    size_t block_first;
};

static void examine_initial_wake_b069d6ad_cpu_block_thunk_forward(
    void* dim_ptr, size_t, int lane, void* payload_ptr)
{
    wp::launch_bounds_t<1>* dim = (wp::launch_bounds_t<1>*)dim_ptr;
    examine_initial_wake_b069d6ad_cpu_block_payload_forward* payload = (examine_initial_wake_b069d6ad_cpu_block_payload_forward*)payload_ptr;
    wp::tile_shared_storage_t::bind(payload->tile_mem);
    const size_t task_index = payload->block_first + (size_t)lane;
    examine_initial_wake_b069d6ad_cpu_kernel_forward<false>(*dim, task_index, payload->args);
}

extern "C" {

// Python CPU entry points
WP_API void examine_initial_wake_b069d6ad_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_examine_initial_wake_b069d6ad *_wp_args)
{
    constexpr size_t block_dim = (size_t)WP_TILE_BLOCK_DIM;
    const size_t total = dim->size;
    size_t block_first = 0;
    size_t block_id = 0;

    while (block_first < total)
    {
        const size_t remaining = total - block_first;
        const int active_count = (int)(remaining < block_dim ? remaining : block_dim);
        wp::tile_shared_storage_t tile_mem;
        examine_initial_wake_b069d6ad_cpu_block_payload_forward payload = { _wp_args, &tile_mem, block_first };
        if (!wp_cpu_run_block(
                WP_TILE_BLOCK_DIM, active_count, &examine_initial_wake_b069d6ad_cpu_block_thunk_forward, dim, block_id, &payload))
            return;
        block_first += (size_t)active_count;
        ++block_id;
    }
}

} // extern C

