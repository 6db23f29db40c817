#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 1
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


// /work/main/warpcrack/window/chebyshev.py:176
static wp::int32 _series_start_0(
    wp::float64 var_x,
    wp::int32 var_m)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 10;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    //---------
    // forward
    // def _series_start(x: wp.float64, m: int) -> int:                                       <L 177>
    // return m + 10 + int(x)                                                                 <L 180>
    var_1 = wp::add(var_m, var_0);
    var_2 = wp::int(var_x);
    var_3 = wp::add(var_1, var_2);
    return var_3;
}


// /work/main/warpcrack/window/chebyshev.py:183
static void store_series_0(
    wp::array_t<wp::float64> var_series,
    wp::int32 var_r,
    wp::int32 var_row,
    wp::float64 var_x,
    wp::int32 var_m,
    bool var_normalised)
{
    //---------
    // primal vars
    wp::float64 var_0;
    bool var_1;
    wp::float64 var_2;
    const wp::int32 var_3 = 0;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::range_t var_7;
    wp::int32 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    wp::int32 var_14;
    const wp::int32 var_15 = 0;
    const wp::int32 var_16 = -1;
    wp::range_t var_17;
    wp::int32 var_18;
    wp::float64 var_19;
    wp::float32 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    bool var_25;
    bool var_26;
    bool var_27;
    wp::float64 var_28;
    wp::float64 var_29;
    wp::float64 var_30;
    wp::float64 var_31;
    bool var_32;
    wp::float64 var_33;
    wp::float64 var_34;
    wp::float64 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    const wp::int32 var_39 = 0;
    const wp::int32 var_40 = 1;
    wp::int32 var_41;
    const wp::int32 var_42 = 1;
    wp::range_t var_43;
    wp::int32 var_44;
    wp::float64* var_45;
    wp::float64 var_46;
    const wp::int32 var_47 = 3;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    //---------
    // forward
    // def store_series(series: wp.array3d(dtype=wp.float64), r: int, row: int, x: wp.float64, m: int, normalised: bool):       <L 184>
    // if x <= wp.float64(1e-300):                                                            <L 190>
    var_0 = 1e-300;
    var_1 = (var_x <= var_0);
    if (var_1) {
        // series[r, row, 0] = wp.float64(1.0)                                                <L 191>
        var_2 = 1.0;
        wp::array_store(var_series, var_r, var_row, var_3, var_2);
        // for n in range(1, m + 1):                                                          <L 192>
        var_5 = wp::add(var_m, var_4);
        var_7 = wp::range(var_6, var_5);
        start_for_0:;
            if (iter_cmp(var_7) == 0) goto end_for_0;
            var_8 = wp::iter_next(var_7);
            // series[r, row, n] = wp.float64(0.0)                                            <L 193>
            var_9 = 0.0;
            wp::array_store(var_series, var_r, var_row, var_8, var_9);
            goto start_for_0;
        end_for_0:;
        // return                                                                             <L 194>
        return;
    }
    // q = wp.float64(0.0)                                                                    <L 195>
    var_10 = 0.0;
    // tail = wp.float64(0.0)  # sum_{k >= n} prod_{i = n..k} q_i (over k <= m if normalised)       <L 196>
    var_11 = 0.0;
    // two_over_x = wp.float64(2.0) / x                                                       <L 197>
    var_12 = 2.0;
    var_13 = wp::div(var_12, var_x);
    // for k in range(_series_start(x, m), 0, -1):                                            <L 198>
    var_14 = _series_start_0(var_x, var_m);
    var_17 = wp::range(var_14, var_15, var_16);
    start_for_3:;
        if (iter_cmp(var_17) == 0) goto end_for_3;
        var_18 = wp::iter_next(var_17);
        // q = wp.float64(1.0) / (wp.float64(float(k)) * two_over_x + q)                      <L 199>
        var_19 = 1.0;
        var_20 = wp::float(var_18);
        var_21 = wp::float64(var_20);
        var_22 = wp::mul(var_21, var_13);
        var_23 = wp::add(var_22, var_10);
        var_24 = wp::div(var_19, var_23);
        // if k <= m or not normalised:                                                       <L 200>
        var_26 = (var_18 <= var_m);
        var_25 = var_26;
        if (!var_25) {
            var_27 = wp::unot(var_normalised);
            var_25 = var_25 || var_27;
        }
        if (var_25) {
            // tail = q * (wp.float64(1.0) + tail)                                            <L 201>
            var_28 = 1.0;
            var_29 = wp::add(var_28, var_11);
            var_30 = wp::mul(var_24, var_29);
        }
        var_31 = wp::where(var_25, var_30, var_11);
        // if k <= m:                                                                         <L 202>
        var_32 = (var_18 <= var_m);
        if (var_32) {
            // series[r, row, k] = q                                                          <L 203>
            wp::array_store(var_series, var_r, var_row, var_18, var_24);
        }
        wp::assign(var_10, var_24);
        wp::assign(var_11, var_31);
        goto start_for_3;
    end_for_3:;
    // f = wp.float64(1.0) / (wp.float64(1.0) + wp.float64(2.0) * tail)                       <L 204>
    var_33 = 1.0;
    var_34 = 1.0;
    var_35 = 2.0;
    var_36 = wp::mul(var_35, var_11);
    var_37 = wp::add(var_34, var_36);
    var_38 = wp::div(var_33, var_37);
    // series[r, row, 0] = f                                                                  <L 205>
    wp::array_store(var_series, var_r, var_row, var_39, var_38);
    // for n in range(1, m + 1):                                                              <L 206>
    var_41 = wp::add(var_m, var_40);
    var_43 = wp::range(var_42, var_41);
    start_for_5:;
        if (iter_cmp(var_43) == 0) goto end_for_5;
        var_44 = wp::iter_next(var_43);
        // f = f * series[r, row, n]                                                          <L 207>
        var_45 = wp::address(var_series, var_r, var_row, var_44);
        var_48 = wp::load(var_45, var_series, var_47);
        var_46 = wp::mul(var_38, var_48);
        // series[r, row, n] = wp.float64(2.0) * f                                            <L 208>
        var_49 = 2.0;
        var_50 = wp::mul(var_49, var_46);
        wp::array_store(var_series, var_r, var_row, var_44, var_50);
        wp::assign(var_38, var_46);
        goto start_for_5;
    end_for_5:;
}


// /work/main/warpcrack/window/chebyshev.py:232
static wp::int32 fill_series_0(
    wp::array_t<wp::float64> var_series,
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    wp::array_t<wp::int32> var_order,
    wp::int32 var_r,
    wp::float64 var_z,
    wp::float64 var_spectral_radius,
    wp::int32 var_max_order,
    wp::float64 var_tolerance)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 8;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    const bool var_3 = false;
    wp::int32 var_4;
    wp::float64 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::range_t var_8;
    wp::int32 var_9;
    wp::float64* var_10;
    wp::float64 var_11;
    const wp::int32 var_12 = 3;
    wp::float64 var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    bool var_16;
    wp::int32 var_17;
    wp::float64 var_18;
    wp::float64 var_19;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    const wp::int32 var_26 = 0;
    wp::float64* var_27;
    wp::float64 var_28;
    const wp::int32 var_29 = 3;
    wp::float64 var_30;
    wp::float64 var_31;
    const wp::int32 var_32 = 1;
    wp::float64* var_33;
    wp::float64 var_34;
    const wp::int32 var_35 = 3;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    const wp::int32 var_40 = 8;
    const wp::int32 var_41 = 0;
    const wp::int32 var_42 = 1;
    bool var_43;
    wp::float64 var_44;
    wp::float64 var_45;
    wp::float64 var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    wp::float64 var_51;
    const wp::int32 var_52 = 1;
    const wp::int32 var_53 = 1;
    wp::range_t var_54;
    wp::int32 var_55;
    wp::float64 var_56;
    wp::float64 var_57;
    wp::float64* var_58;
    wp::float64 var_59;
    const wp::int32 var_60 = 3;
    wp::float64 var_61;
    wp::float64 var_62;
    wp::float64 var_63;
    wp::float64 var_64;
    wp::float64 var_65;
    wp::float64 var_66;
    wp::float64 var_67;
    wp::float64 var_68;
    wp::float64 var_69;
    wp::float64 var_70;
    wp::float64 var_71;
    const wp::int32 var_72 = 1;
    wp::int32 var_73;
    wp::int32 var_74;
    const wp::int32 var_75 = 0;
    const wp::int32 var_76 = 1;
    wp::int32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float64 var_81;
    wp::float64 var_82;
    const bool var_83 = true;
    const wp::int32 var_84 = 1;
    const wp::int32 var_85 = 1;
    wp::int32 var_86;
    wp::float32 var_87;
    wp::float32 var_88;
    wp::float32 var_89;
    wp::float64 var_90;
    wp::float64 var_91;
    const bool var_92 = true;
    const wp::int32 var_93 = 2;
    const wp::int32 var_94 = 1;
    wp::int32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float64 var_99;
    wp::float64 var_100;
    const bool var_101 = true;
    const wp::int32 var_102 = 3;
    const wp::int32 var_103 = 1;
    wp::int32 var_104;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::float64 var_108;
    wp::float64 var_109;
    const bool var_110 = true;
    const wp::int32 var_111 = 4;
    const wp::int32 var_112 = 1;
    wp::int32 var_113;
    wp::float32 var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    wp::float64 var_117;
    wp::float64 var_118;
    const bool var_119 = true;
    const wp::int32 var_120 = 5;
    const wp::int32 var_121 = 1;
    wp::int32 var_122;
    wp::float32 var_123;
    wp::float32 var_124;
    wp::float32 var_125;
    wp::float64 var_126;
    wp::float64 var_127;
    const bool var_128 = true;
    const wp::int32 var_129 = 6;
    const wp::int32 var_130 = 1;
    wp::int32 var_131;
    wp::float32 var_132;
    wp::float32 var_133;
    wp::float32 var_134;
    wp::float64 var_135;
    wp::float64 var_136;
    const bool var_137 = true;
    const wp::int32 var_138 = 7;
    const wp::int32 var_139 = 1;
    wp::int32 var_140;
    wp::float32 var_141;
    wp::float32 var_142;
    wp::float32 var_143;
    wp::float64 var_144;
    wp::float64 var_145;
    const bool var_146 = true;
    const wp::int32 var_147 = 1;
    wp::int32 var_148;
    wp::range_t var_149;
    wp::int32 var_150;
    wp::int32 var_151;
    wp::vec_t<8, wp::float64> var_152;
    const wp::int32 var_153 = 0;
    wp::float64* var_154;
    wp::float64 var_155;
    const wp::int32 var_156 = 3;
    wp::float64 var_157;
    const wp::int32 var_158 = 1;
    wp::float64* var_159;
    wp::float64 var_160;
    const wp::int32 var_161 = 3;
    wp::float64 var_162;
    const wp::int32 var_163 = 2;
    wp::float64* var_164;
    wp::float64 var_165;
    const wp::int32 var_166 = 3;
    wp::float64 var_167;
    const wp::int32 var_168 = 3;
    wp::float64* var_169;
    wp::float64 var_170;
    const wp::int32 var_171 = 3;
    wp::float64 var_172;
    const wp::int32 var_173 = 4;
    wp::float64* var_174;
    wp::float64 var_175;
    const wp::int32 var_176 = 3;
    wp::float64 var_177;
    const wp::int32 var_178 = 5;
    wp::float64* var_179;
    wp::float64 var_180;
    const wp::int32 var_181 = 3;
    wp::float64 var_182;
    const wp::int32 var_183 = 6;
    wp::float64* var_184;
    wp::float64 var_185;
    const wp::int32 var_186 = 3;
    wp::float64 var_187;
    const wp::int32 var_188 = 7;
    wp::float64* var_189;
    wp::float64 var_190;
    const wp::int32 var_191 = 3;
    wp::float64 var_192;
    //---------
    // forward
    // def fill_series(series: wp.array3d(dtype=wp.float64), samples: wp.array2d(dtype=sample_vector),       <L 233>
    // last = SAMPLES - 1  # the sample row of theta = 1                                      <L 238>
    var_2 = wp::sub(var_0, var_1);
    // store_series(series, r, last, z, max_order, False)                                     <L 239>
    store_series_0(var_series, var_r, var_2, var_z, var_max_order, var_3);
    // m = max_order                                                                          <L 240>
    var_4 = wp::copy(var_max_order);
    // kept = wp.float64(0.0)                                                                 <L 241>
    var_5 = 0.0;
    // for n in range(max_order + 1):                                                         <L 242>
    var_7 = wp::add(var_max_order, var_6);
    var_8 = wp::range(var_7);
    start_for_0:;
        if (iter_cmp(var_8) == 0) goto end_for_0;
        var_9 = wp::iter_next(var_8);
        // kept += series[r, last, n]                                                         <L 243>
        var_10 = wp::address(var_series, var_r, var_2, var_9);
        var_13 = wp::load(var_10, var_series, var_12);
        var_11 = wp::add(var_5, var_13);
        // if wp.float64(1.0) - kept < tolerance:                                             <L 244>
        var_14 = 1.0;
        var_15 = wp::sub(var_14, var_11);
        var_16 = (var_15 < var_tolerance);
        if (var_16) {
            // m = n                                                                          <L 245>
            var_17 = wp::copy(var_9);
            // break                                                                          <L 246>
            wp::assign(var_4, var_17);
            wp::assign(var_5, var_11);
            goto end_for_0;
        }
        var_18 = wp::where(var_16, var_5, var_11);
        wp::assign(var_5, var_18);
        goto start_for_0;
    end_for_0:;
    // order[r] = m                                                                           <L 247>
    wp::array_store(var_order, var_r, var_4);
    // scale = wp.float64(2.0) / spectral_radius * (wp.float64(1.0) + wp.float64(4.0) * tolerance)       <L 252>
    var_19 = 2.0;
    var_20 = wp::div(var_19, var_spectral_radius);
    var_21 = 1.0;
    var_22 = 4.0;
    var_23 = wp::mul(var_22, var_tolerance);
    var_24 = wp::add(var_21, var_23);
    var_25 = wp::mul(var_20, var_24);
    // f0 = series[r, last, 0]                                                                <L 253>
    var_27 = wp::address(var_series, var_r, var_2, var_26);
    var_30 = wp::load(var_27, var_series, var_29);
    var_28 = wp::copy(var_30);
    // f1 = wp.float64(0.5) * series[r, last, 1]                                              <L 254>
    var_31 = 0.5;
    var_33 = wp::address(var_series, var_r, var_2, var_32);
    var_36 = wp::load(var_33, var_series, var_35);
    var_34 = wp::mul(var_31, var_36);
    // previous = z * (f0 + f1)                                                               <L 255>
    var_37 = wp::add(var_28, var_34);
    var_38 = wp::mul(var_z, var_37);
    // series[r, DHAT_ROW, 0] = scale * previous                                              <L 256>
    var_39 = wp::mul(var_25, var_38);
    wp::array_store(var_series, var_r, var_40, var_41, var_39);
    // if m >= 1:                                                                             <L 257>
    var_43 = (var_4 >= var_42);
    if (var_43) {
        // current = previous + f0 - wp.float64(1.0)                                          <L 258>
        var_44 = wp::add(var_38, var_28);
        var_45 = 1.0;
        var_46 = wp::sub(var_44, var_45);
        // series[r, DHAT_ROW, 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))       <L 259>
        var_47 = 2.0;
        var_48 = wp::mul(var_25, var_47);
        var_49 = 0.0;
        var_50 = wp::max(var_46, var_49);
        var_51 = wp::mul(var_48, var_50);
        wp::array_store(var_series, var_r, var_40, var_52, var_51);
        // for n in range(1, m):                                                              <L 260>
        var_54 = wp::range(var_53, var_4);
        start_for_2:;
            if (iter_cmp(var_54) == 0) goto end_for_2;
            var_55 = wp::iter_next(var_54);
            // following = wp.float64(2.0) * (wp.float64(0.5) * series[r, last, n] + current) - previous       <L 261>
            var_56 = 2.0;
            var_57 = 0.5;
            var_58 = wp::address(var_series, var_r, var_2, var_55);
            var_61 = wp::load(var_58, var_series, var_60);
            var_59 = wp::mul(var_57, var_61);
            var_62 = wp::add(var_59, var_46);
            var_63 = wp::mul(var_56, var_62);
            var_64 = wp::sub(var_63, var_38);
            // previous = current                                                             <L 262>
            var_65 = wp::copy(var_46);
            // current = following                                                            <L 263>
            var_66 = wp::copy(var_64);
            // series[r, DHAT_ROW, n + 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))       <L 264>
            var_67 = 2.0;
            var_68 = wp::mul(var_25, var_67);
            var_69 = 0.0;
            var_70 = wp::max(var_66, var_69);
            var_71 = wp::mul(var_68, var_70);
            var_73 = wp::add(var_55, var_72);
            wp::array_store(var_series, var_r, var_40, var_73, var_71);
            wp::assign(var_38, var_65);
            wp::assign(var_46, var_66);
            goto start_for_2;
        end_for_2:;
    }
    var_74 = wp::where(var_43, var_55, var_9);
    // for j in range(SAMPLES):                                                               <L 265>
    // store_series(series, r, j, z * wp.float64(float(j + 1) / float(SAMPLES)), m, True)       <L 266>
    var_77 = wp::add(var_75, var_76);
    var_78 = wp::float(var_77);
    var_79 = wp::float(var_0);
    var_80 = wp::div(var_78, var_79);
    var_81 = wp::float64(var_80);
    var_82 = wp::mul(var_z, var_81);
    store_series_0(var_series, var_r, var_75, var_82, var_4, var_83);
    var_86 = wp::add(var_84, var_85);
    var_87 = wp::float(var_86);
    var_88 = wp::float(var_0);
    var_89 = wp::div(var_87, var_88);
    var_90 = wp::float64(var_89);
    var_91 = wp::mul(var_z, var_90);
    store_series_0(var_series, var_r, var_84, var_91, var_4, var_92);
    var_95 = wp::add(var_93, var_94);
    var_96 = wp::float(var_95);
    var_97 = wp::float(var_0);
    var_98 = wp::div(var_96, var_97);
    var_99 = wp::float64(var_98);
    var_100 = wp::mul(var_z, var_99);
    store_series_0(var_series, var_r, var_93, var_100, var_4, var_101);
    var_104 = wp::add(var_102, var_103);
    var_105 = wp::float(var_104);
    var_106 = wp::float(var_0);
    var_107 = wp::div(var_105, var_106);
    var_108 = wp::float64(var_107);
    var_109 = wp::mul(var_z, var_108);
    store_series_0(var_series, var_r, var_102, var_109, var_4, var_110);
    var_113 = wp::add(var_111, var_112);
    var_114 = wp::float(var_113);
    var_115 = wp::float(var_0);
    var_116 = wp::div(var_114, var_115);
    var_117 = wp::float64(var_116);
    var_118 = wp::mul(var_z, var_117);
    store_series_0(var_series, var_r, var_111, var_118, var_4, var_119);
    var_122 = wp::add(var_120, var_121);
    var_123 = wp::float(var_122);
    var_124 = wp::float(var_0);
    var_125 = wp::div(var_123, var_124);
    var_126 = wp::float64(var_125);
    var_127 = wp::mul(var_z, var_126);
    store_series_0(var_series, var_r, var_120, var_127, var_4, var_128);
    var_131 = wp::add(var_129, var_130);
    var_132 = wp::float(var_131);
    var_133 = wp::float(var_0);
    var_134 = wp::div(var_132, var_133);
    var_135 = wp::float64(var_134);
    var_136 = wp::mul(var_z, var_135);
    store_series_0(var_series, var_r, var_129, var_136, var_4, var_137);
    var_140 = wp::add(var_138, var_139);
    var_141 = wp::float(var_140);
    var_142 = wp::float(var_0);
    var_143 = wp::div(var_141, var_142);
    var_144 = wp::float64(var_143);
    var_145 = wp::mul(var_z, var_144);
    store_series_0(var_series, var_r, var_138, var_145, var_4, var_146);
    // for n in range(m + 1):                                                                 <L 267>
    var_148 = wp::add(var_4, var_147);
    var_149 = wp::range(var_148);
    var_150 = wp::copy(var_138);
    start_for_4:;
        if (iter_cmp(var_149) == 0) goto end_for_4;
        var_151 = wp::iter_next(var_149);
        // packed = sample_vector()                                                           <L 268>
        var_152 = wp::vec_t<8, wp::float64>();
        // for j in range(SAMPLES):                                                           <L 269>
        // packed[j] = series[r, j, n]                                                        <L 270>
        var_154 = wp::address(var_series, var_r, var_153, var_151);
        var_157 = wp::load(var_154, var_series, var_156);
        var_155 = wp::copy(var_157);
        wp::assign_inplace(var_152, var_153, var_155);
        var_159 = wp::address(var_series, var_r, var_158, var_151);
        var_162 = wp::load(var_159, var_series, var_161);
        var_160 = wp::copy(var_162);
        wp::assign_inplace(var_152, var_158, var_160);
        var_164 = wp::address(var_series, var_r, var_163, var_151);
        var_167 = wp::load(var_164, var_series, var_166);
        var_165 = wp::copy(var_167);
        wp::assign_inplace(var_152, var_163, var_165);
        var_169 = wp::address(var_series, var_r, var_168, var_151);
        var_172 = wp::load(var_169, var_series, var_171);
        var_170 = wp::copy(var_172);
        wp::assign_inplace(var_152, var_168, var_170);
        var_174 = wp::address(var_series, var_r, var_173, var_151);
        var_177 = wp::load(var_174, var_series, var_176);
        var_175 = wp::copy(var_177);
        wp::assign_inplace(var_152, var_173, var_175);
        var_179 = wp::address(var_series, var_r, var_178, var_151);
        var_182 = wp::load(var_179, var_series, var_181);
        var_180 = wp::copy(var_182);
        wp::assign_inplace(var_152, var_178, var_180);
        var_184 = wp::address(var_series, var_r, var_183, var_151);
        var_187 = wp::load(var_184, var_series, var_186);
        var_185 = wp::copy(var_187);
        wp::assign_inplace(var_152, var_183, var_185);
        var_189 = wp::address(var_series, var_r, var_188, var_151);
        var_192 = wp::load(var_189, var_series, var_191);
        var_190 = wp::copy(var_192);
        wp::assign_inplace(var_152, var_188, var_190);
        // samples[r, n] = packed                                                             <L 271>
        wp::array_store(var_samples, var_r, var_151, var_152);
        wp::assign(var_150, var_188);
        goto start_for_4;
    end_for_4:;
    // return m                                                                               <L 272>
    return var_4;
}


// /work/main/warpcrack/window/chebyshev.py:176
static void adj__series_start_0(
    wp::float64 var_x,
    wp::int32 var_m,
    wp::float64 & adj_x,
    wp::int32 & adj_m,
    wp::int32 & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 10;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::int32 adj_2 = {};
    wp::int32 adj_3 = {};
    //---------
    // forward
    // def _series_start(x: wp.float64, m: int) -> int:                                       <L 177>
    // return m + 10 + int(x)                                                                 <L 180>
    var_1 = wp::add(var_m, var_0);
    var_2 = wp::int(var_x);
    var_3 = wp::add(var_1, var_2);
    goto label0;
    //---------
    // reverse
    label0:;
    adj_3 += adj_ret;
    wp::adj_add(var_1, var_2, adj_1, adj_2, adj_3);
    wp::adj_add(var_m, var_0, adj_m, adj_0, adj_1);
    // adj: return m + 10 + int(x)                                                            <L 180>
    // adj: def _series_start(x: wp.float64, m: int) -> int:                                  <L 177>
    return;
}


// /work/main/warpcrack/window/chebyshev.py:183
static void adj_store_series_0(
    wp::array_t<wp::float64> var_series,
    wp::int32 var_r,
    wp::int32 var_row,
    wp::float64 var_x,
    wp::int32 var_m,
    bool var_normalised,
    wp::array_t<wp::float64> & adj_series,
    wp::int32 & adj_r,
    wp::int32 & adj_row,
    wp::float64 & adj_x,
    wp::int32 & adj_m,
    bool & adj_normalised)
{
    //---------
    // primal vars
    wp::float64 var_0;
    bool var_1;
    wp::float64 var_2;
    const wp::int32 var_3 = 0;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::range_t var_7;
    wp::int32 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    wp::int32 var_14;
    const wp::int32 var_15 = 0;
    const wp::int32 var_16 = -1;
    wp::range_t var_17;
    wp::int32 var_18;
    wp::float64 var_19;
    wp::float32 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    bool var_25;
    bool var_26;
    bool var_27;
    wp::float64 var_28;
    wp::float64 var_29;
    wp::float64 var_30;
    wp::float64 var_31;
    bool var_32;
    wp::float64 var_33;
    wp::float64 var_34;
    wp::float64 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    const wp::int32 var_39 = 0;
    const wp::int32 var_40 = 1;
    wp::int32 var_41;
    const wp::int32 var_42 = 1;
    wp::range_t var_43;
    wp::int32 var_44;
    wp::float64* var_45;
    wp::float64 var_46;
    const wp::int32 var_47 = 3;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    //---------
    // dual vars
    wp::float64 adj_0 = {};
    bool adj_1 = {};
    wp::float64 adj_2 = {};
    wp::int32 adj_3 = {};
    wp::int32 adj_4 = {};
    wp::int32 adj_5 = {};
    wp::int32 adj_6 = {};
    wp::range_t adj_7 = {};
    wp::int32 adj_8 = {};
    wp::float64 adj_9 = {};
    wp::float64 adj_10 = {};
    wp::float64 adj_11 = {};
    wp::float64 adj_12 = {};
    wp::float64 adj_13 = {};
    wp::int32 adj_14 = {};
    wp::int32 adj_15 = {};
    wp::int32 adj_16 = {};
    wp::range_t adj_17 = {};
    wp::int32 adj_18 = {};
    wp::float64 adj_19 = {};
    wp::float32 adj_20 = {};
    wp::float64 adj_21 = {};
    wp::float64 adj_22 = {};
    wp::float64 adj_23 = {};
    wp::float64 adj_24 = {};
    bool adj_25 = {};
    bool adj_26 = {};
    bool adj_27 = {};
    wp::float64 adj_28 = {};
    wp::float64 adj_29 = {};
    wp::float64 adj_30 = {};
    wp::float64 adj_31 = {};
    bool adj_32 = {};
    wp::float64 adj_33 = {};
    wp::float64 adj_34 = {};
    wp::float64 adj_35 = {};
    wp::float64 adj_36 = {};
    wp::float64 adj_37 = {};
    wp::float64 adj_38 = {};
    wp::int32 adj_39 = {};
    wp::int32 adj_40 = {};
    wp::int32 adj_41 = {};
    wp::int32 adj_42 = {};
    wp::range_t adj_43 = {};
    wp::int32 adj_44 = {};
    wp::float64 adj_45 = {};
    wp::float64 adj_46 = {};
    wp::int32 adj_47 = {};
    wp::float64 adj_48 = {};
    wp::float64 adj_49 = {};
    wp::float64 adj_50 = {};
    //---------
    // forward
    // def store_series(series: wp.array3d(dtype=wp.float64), r: int, row: int, x: wp.float64, m: int, normalised: bool):       <L 184>
    // if x <= wp.float64(1e-300):                                                            <L 190>
    var_0 = 1e-300;
    var_1 = (var_x <= var_0);
    if (var_1) {
        // series[r, row, 0] = wp.float64(1.0)                                                <L 191>
        var_2 = 1.0;
        // wp::array_store(var_series, var_r, var_row, var_3, var_2);
        // for n in range(1, m + 1):                                                          <L 192>
        var_5 = wp::add(var_m, var_4);
        var_7 = wp::range(var_6, var_5);
        // return                                                                             <L 194>
        goto label2;
    }
    // q = wp.float64(0.0)                                                                    <L 195>
    var_10 = 0.0;
    // tail = wp.float64(0.0)  # sum_{k >= n} prod_{i = n..k} q_i (over k <= m if normalised)       <L 196>
    var_11 = 0.0;
    // two_over_x = wp.float64(2.0) / x                                                       <L 197>
    var_12 = 2.0;
    var_13 = wp::div(var_12, var_x);
    // for k in range(_series_start(x, m), 0, -1):                                            <L 198>
    var_14 = _series_start_0(var_x, var_m);
    var_17 = wp::range(var_14, var_15, var_16);
    // f = wp.float64(1.0) / (wp.float64(1.0) + wp.float64(2.0) * tail)                       <L 204>
    var_33 = 1.0;
    var_34 = 1.0;
    var_35 = 2.0;
    var_36 = wp::mul(var_35, var_11);
    var_37 = wp::add(var_34, var_36);
    var_38 = wp::div(var_33, var_37);
    // series[r, row, 0] = f                                                                  <L 205>
    // wp::array_store(var_series, var_r, var_row, var_39, var_38);
    // for n in range(1, m + 1):                                                              <L 206>
    var_41 = wp::add(var_m, var_40);
    var_43 = wp::range(var_42, var_41);
    //---------
    // reverse
    var_43 = wp::iter_reverse(var_43);
    start_for_5:;
        if (iter_cmp(var_43) == 0) goto end_for_5;
        var_44 = wp::iter_next(var_43);
    	adj_45 = {};
    	adj_46 = {};
    	adj_47 = {};
    	adj_48 = {};
    	adj_49 = {};
    	adj_50 = {};
        // f = f * series[r, row, n]                                                          <L 207>
        var_45 = wp::address(var_series, var_r, var_row, var_44);
        var_48 = wp::load(var_45, var_series, var_47);
        var_46 = wp::mul(var_38, var_48);
        // series[r, row, n] = wp.float64(2.0) * f                                            <L 208>
        var_49 = 2.0;
        var_50 = wp::mul(var_49, var_46);
        // wp::array_store(var_series, var_r, var_row, var_44, var_50);
        wp::assign(var_38, var_46);
        wp::adj_assign(var_38, var_46, adj_38, adj_46);
        wp::adj_array_store(var_series, var_r, var_row, var_44, var_50, adj_series, adj_r, adj_row, adj_44, adj_50);
        wp::adj_mul(var_49, var_46, adj_49, adj_46, adj_50);
        // adj: series[r, row, n] = wp.float64(2.0) * f                                       <L 208>
        wp::adj_mul(var_38, var_48, adj_38, adj_45, adj_46);
        wp::adj_address(var_series, var_r, var_row, var_44, adj_series, adj_r, adj_row, adj_44, adj_45);
        // adj: f = f * series[r, row, n]                                                     <L 207>
    	goto start_for_5;
    end_for_5:;
    wp::adj_add(var_m, var_40, adj_m, adj_40, adj_41);
    // adj: for n in range(1, m + 1):                                                         <L 206>
    wp::adj_array_store(var_series, var_r, var_row, var_39, var_38, adj_series, adj_r, adj_row, adj_39, adj_38);
    // adj: series[r, row, 0] = f                                                             <L 205>
    wp::adj_div(var_33, var_37, var_38, adj_33, adj_37, adj_38);
    wp::adj_add(var_34, var_36, adj_34, adj_36, adj_37);
    wp::adj_mul(var_35, var_11, adj_35, adj_11, adj_36);
    // adj: f = wp.float64(1.0) / (wp.float64(1.0) + wp.float64(2.0) * tail)                  <L 204>
    var_17 = wp::iter_reverse(var_17);
    start_for_3:;
        if (iter_cmp(var_17) == 0) goto end_for_3;
        var_18 = wp::iter_next(var_17);
    	adj_19 = {};
    	adj_20 = {};
    	adj_21 = {};
    	adj_22 = {};
    	adj_23 = {};
    	adj_24 = {};
    	adj_25 = {};
    	adj_26 = {};
    	adj_27 = {};
    	adj_28 = {};
    	adj_29 = {};
    	adj_30 = {};
    	adj_31 = {};
    	adj_32 = {};
        // q = wp.float64(1.0) / (wp.float64(float(k)) * two_over_x + q)                      <L 199>
        var_19 = 1.0;
        var_20 = wp::float(var_18);
        var_21 = wp::float64(var_20);
        var_22 = wp::mul(var_21, var_13);
        var_23 = wp::add(var_22, var_10);
        var_24 = wp::div(var_19, var_23);
        // if k <= m or not normalised:                                                       <L 200>
        var_26 = (var_18 <= var_m);
        var_25 = var_26;
        if (!var_25) {
            var_27 = wp::unot(var_normalised);
            var_25 = var_25 || var_27;
        }
        if (var_25) {
            // tail = q * (wp.float64(1.0) + tail)                                            <L 201>
            var_28 = 1.0;
            var_29 = wp::add(var_28, var_11);
            var_30 = wp::mul(var_24, var_29);
        }
        var_31 = wp::where(var_25, var_30, var_11);
        // if k <= m:                                                                         <L 202>
        var_32 = (var_18 <= var_m);
        if (var_32) {
            // series[r, row, k] = q                                                          <L 203>
            // wp::array_store(var_series, var_r, var_row, var_18, var_24);
        }
        wp::assign(var_10, var_24);
        wp::assign(var_11, var_31);
        wp::adj_assign(var_11, var_31, adj_11, adj_31);
        wp::adj_assign(var_10, var_24, adj_10, adj_24);
        if (var_32) {
            wp::adj_array_store(var_series, var_r, var_row, var_18, var_24, adj_series, adj_r, adj_row, adj_18, adj_24);
            // adj: series[r, row, k] = q                                                     <L 203>
        }
        // adj: if k <= m:                                                                    <L 202>
        wp::adj_where(var_25, var_30, var_11, adj_25, adj_30, adj_11, adj_31);
        if (var_25) {
            wp::adj_mul(var_24, var_29, adj_24, adj_29, adj_30);
            wp::adj_add(var_28, var_11, adj_28, adj_11, adj_29);
            // adj: tail = q * (wp.float64(1.0) + tail)                                       <L 201>
        }
        if (!var_25) {
        }
        // adj: if k <= m or not normalised:                                                  <L 200>
        wp::adj_div(var_19, var_23, var_24, adj_19, adj_23, adj_24);
        wp::adj_add(var_22, var_10, adj_22, adj_10, adj_23);
        wp::adj_mul(var_21, var_13, adj_21, adj_13, adj_22);
        wp::adj_float64(var_20, adj_20, adj_21);
        wp::adj_float(var_18, adj_18, adj_20);
        // adj: q = wp.float64(1.0) / (wp.float64(float(k)) * two_over_x + q)                 <L 199>
    	goto start_for_3;
    end_for_3:;
    adj__series_start_0(var_x, var_m, adj_x, adj_m, adj_14);
    // adj: for k in range(_series_start(x, m), 0, -1):                                       <L 198>
    wp::adj_div(var_12, var_x, var_13, adj_12, adj_x, adj_13);
    // adj: two_over_x = wp.float64(2.0) / x                                                  <L 197>
    // adj: tail = wp.float64(0.0)  # sum_{k >= n} prod_{i = n..k} q_i (over k <= m if normalised)  <L 196>
    // adj: q = wp.float64(0.0)                                                               <L 195>
    if (var_1) {
        label2:;
        // adj: return                                                                        <L 194>
        var_7 = wp::iter_reverse(var_7);
        start_for_0:;
            if (iter_cmp(var_7) == 0) goto end_for_0;
            var_8 = wp::iter_next(var_7);
        	adj_9 = {};
            // series[r, row, n] = wp.float64(0.0)                                            <L 193>
            var_9 = 0.0;
            // wp::array_store(var_series, var_r, var_row, var_8, var_9);
            wp::adj_array_store(var_series, var_r, var_row, var_8, var_9, adj_series, adj_r, adj_row, adj_8, adj_9);
            // adj: series[r, row, n] = wp.float64(0.0)                                       <L 193>
        	goto start_for_0;
        end_for_0:;
        wp::adj_add(var_m, var_4, adj_m, adj_4, adj_5);
        // adj: for n in range(1, m + 1):                                                     <L 192>
        wp::adj_array_store(var_series, var_r, var_row, var_3, var_2, adj_series, adj_r, adj_row, adj_3, adj_2);
        // adj: series[r, row, 0] = wp.float64(1.0)                                           <L 191>
    }
    // adj: if x <= wp.float64(1e-300):                                                       <L 190>
    // adj: def store_series(series: wp.array3d(dtype=wp.float64), r: int, row: int, x: wp.float64, m: int, normalised: bool):  <L 184>
    return;
}


// /work/main/warpcrack/window/chebyshev.py:232
static void adj_fill_series_0(
    wp::array_t<wp::float64> var_series,
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    wp::array_t<wp::int32> var_order,
    wp::int32 var_r,
    wp::float64 var_z,
    wp::float64 var_spectral_radius,
    wp::int32 var_max_order,
    wp::float64 var_tolerance,
    wp::array_t<wp::float64> & adj_series,
    wp::array_t<wp::vec_t<8, wp::float64>> & adj_samples,
    wp::array_t<wp::int32> & adj_order,
    wp::int32 & adj_r,
    wp::float64 & adj_z,
    wp::float64 & adj_spectral_radius,
    wp::int32 & adj_max_order,
    wp::float64 & adj_tolerance,
    wp::int32 & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 8;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    const bool var_3 = false;
    wp::int32 var_4;
    wp::float64 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::range_t var_8;
    wp::int32 var_9;
    wp::float64* var_10;
    wp::float64 var_11;
    const wp::int32 var_12 = 3;
    wp::float64 var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    bool var_16;
    wp::int32 var_17;
    wp::float64 var_18;
    wp::float64 var_19;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    const wp::int32 var_26 = 0;
    wp::float64* var_27;
    wp::float64 var_28;
    const wp::int32 var_29 = 3;
    wp::float64 var_30;
    wp::float64 var_31;
    const wp::int32 var_32 = 1;
    wp::float64* var_33;
    wp::float64 var_34;
    const wp::int32 var_35 = 3;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    const wp::int32 var_40 = 8;
    const wp::int32 var_41 = 0;
    const wp::int32 var_42 = 1;
    bool var_43;
    wp::float64 var_44;
    wp::float64 var_45;
    wp::float64 var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    wp::float64 var_51;
    const wp::int32 var_52 = 1;
    const wp::int32 var_53 = 1;
    wp::range_t var_54;
    wp::int32 var_55;
    wp::float64 var_56;
    wp::float64 var_57;
    wp::float64* var_58;
    wp::float64 var_59;
    const wp::int32 var_60 = 3;
    wp::float64 var_61;
    wp::float64 var_62;
    wp::float64 var_63;
    wp::float64 var_64;
    wp::float64 var_65;
    wp::float64 var_66;
    wp::float64 var_67;
    wp::float64 var_68;
    wp::float64 var_69;
    wp::float64 var_70;
    wp::float64 var_71;
    const wp::int32 var_72 = 1;
    wp::int32 var_73;
    wp::int32 var_74;
    const wp::int32 var_75 = 0;
    const wp::int32 var_76 = 1;
    wp::int32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float64 var_81;
    wp::float64 var_82;
    const bool var_83 = true;
    const wp::int32 var_84 = 1;
    const wp::int32 var_85 = 1;
    wp::int32 var_86;
    wp::float32 var_87;
    wp::float32 var_88;
    wp::float32 var_89;
    wp::float64 var_90;
    wp::float64 var_91;
    const bool var_92 = true;
    const wp::int32 var_93 = 2;
    const wp::int32 var_94 = 1;
    wp::int32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float64 var_99;
    wp::float64 var_100;
    const bool var_101 = true;
    const wp::int32 var_102 = 3;
    const wp::int32 var_103 = 1;
    wp::int32 var_104;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::float64 var_108;
    wp::float64 var_109;
    const bool var_110 = true;
    const wp::int32 var_111 = 4;
    const wp::int32 var_112 = 1;
    wp::int32 var_113;
    wp::float32 var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    wp::float64 var_117;
    wp::float64 var_118;
    const bool var_119 = true;
    const wp::int32 var_120 = 5;
    const wp::int32 var_121 = 1;
    wp::int32 var_122;
    wp::float32 var_123;
    wp::float32 var_124;
    wp::float32 var_125;
    wp::float64 var_126;
    wp::float64 var_127;
    const bool var_128 = true;
    const wp::int32 var_129 = 6;
    const wp::int32 var_130 = 1;
    wp::int32 var_131;
    wp::float32 var_132;
    wp::float32 var_133;
    wp::float32 var_134;
    wp::float64 var_135;
    wp::float64 var_136;
    const bool var_137 = true;
    const wp::int32 var_138 = 7;
    const wp::int32 var_139 = 1;
    wp::int32 var_140;
    wp::float32 var_141;
    wp::float32 var_142;
    wp::float32 var_143;
    wp::float64 var_144;
    wp::float64 var_145;
    const bool var_146 = true;
    const wp::int32 var_147 = 1;
    wp::int32 var_148;
    wp::range_t var_149;
    wp::int32 var_150;
    wp::int32 var_151;
    wp::vec_t<8, wp::float64> var_152;
    const wp::int32 var_153 = 0;
    wp::float64* var_154;
    wp::float64 var_155;
    const wp::int32 var_156 = 3;
    wp::float64 var_157;
    const wp::int32 var_158 = 1;
    wp::float64* var_159;
    wp::float64 var_160;
    const wp::int32 var_161 = 3;
    wp::float64 var_162;
    const wp::int32 var_163 = 2;
    wp::float64* var_164;
    wp::float64 var_165;
    const wp::int32 var_166 = 3;
    wp::float64 var_167;
    const wp::int32 var_168 = 3;
    wp::float64* var_169;
    wp::float64 var_170;
    const wp::int32 var_171 = 3;
    wp::float64 var_172;
    const wp::int32 var_173 = 4;
    wp::float64* var_174;
    wp::float64 var_175;
    const wp::int32 var_176 = 3;
    wp::float64 var_177;
    const wp::int32 var_178 = 5;
    wp::float64* var_179;
    wp::float64 var_180;
    const wp::int32 var_181 = 3;
    wp::float64 var_182;
    const wp::int32 var_183 = 6;
    wp::float64* var_184;
    wp::float64 var_185;
    const wp::int32 var_186 = 3;
    wp::float64 var_187;
    const wp::int32 var_188 = 7;
    wp::float64* var_189;
    wp::float64 var_190;
    const wp::int32 var_191 = 3;
    wp::float64 var_192;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::int32 adj_2 = {};
    bool adj_3 = {};
    wp::int32 adj_4 = {};
    wp::float64 adj_5 = {};
    wp::int32 adj_6 = {};
    wp::int32 adj_7 = {};
    wp::range_t adj_8 = {};
    wp::int32 adj_9 = {};
    wp::float64 adj_10 = {};
    wp::float64 adj_11 = {};
    wp::int32 adj_12 = {};
    wp::float64 adj_13 = {};
    wp::float64 adj_14 = {};
    wp::float64 adj_15 = {};
    bool adj_16 = {};
    wp::int32 adj_17 = {};
    wp::float64 adj_18 = {};
    wp::float64 adj_19 = {};
    wp::float64 adj_20 = {};
    wp::float64 adj_21 = {};
    wp::float64 adj_22 = {};
    wp::float64 adj_23 = {};
    wp::float64 adj_24 = {};
    wp::float64 adj_25 = {};
    wp::int32 adj_26 = {};
    wp::float64 adj_27 = {};
    wp::float64 adj_28 = {};
    wp::int32 adj_29 = {};
    wp::float64 adj_30 = {};
    wp::float64 adj_31 = {};
    wp::int32 adj_32 = {};
    wp::float64 adj_33 = {};
    wp::float64 adj_34 = {};
    wp::int32 adj_35 = {};
    wp::float64 adj_36 = {};
    wp::float64 adj_37 = {};
    wp::float64 adj_38 = {};
    wp::float64 adj_39 = {};
    wp::int32 adj_40 = {};
    wp::int32 adj_41 = {};
    wp::int32 adj_42 = {};
    bool adj_43 = {};
    wp::float64 adj_44 = {};
    wp::float64 adj_45 = {};
    wp::float64 adj_46 = {};
    wp::float64 adj_47 = {};
    wp::float64 adj_48 = {};
    wp::float64 adj_49 = {};
    wp::float64 adj_50 = {};
    wp::float64 adj_51 = {};
    wp::int32 adj_52 = {};
    wp::int32 adj_53 = {};
    wp::range_t adj_54 = {};
    wp::int32 adj_55 = {};
    wp::float64 adj_56 = {};
    wp::float64 adj_57 = {};
    wp::float64 adj_58 = {};
    wp::float64 adj_59 = {};
    wp::int32 adj_60 = {};
    wp::float64 adj_61 = {};
    wp::float64 adj_62 = {};
    wp::float64 adj_63 = {};
    wp::float64 adj_64 = {};
    wp::float64 adj_65 = {};
    wp::float64 adj_66 = {};
    wp::float64 adj_67 = {};
    wp::float64 adj_68 = {};
    wp::float64 adj_69 = {};
    wp::float64 adj_70 = {};
    wp::float64 adj_71 = {};
    wp::int32 adj_72 = {};
    wp::int32 adj_73 = {};
    wp::int32 adj_74 = {};
    wp::int32 adj_75 = {};
    wp::int32 adj_76 = {};
    wp::int32 adj_77 = {};
    wp::float32 adj_78 = {};
    wp::float32 adj_79 = {};
    wp::float32 adj_80 = {};
    wp::float64 adj_81 = {};
    wp::float64 adj_82 = {};
    bool adj_83 = {};
    wp::int32 adj_84 = {};
    wp::int32 adj_85 = {};
    wp::int32 adj_86 = {};
    wp::float32 adj_87 = {};
    wp::float32 adj_88 = {};
    wp::float32 adj_89 = {};
    wp::float64 adj_90 = {};
    wp::float64 adj_91 = {};
    bool adj_92 = {};
    wp::int32 adj_93 = {};
    wp::int32 adj_94 = {};
    wp::int32 adj_95 = {};
    wp::float32 adj_96 = {};
    wp::float32 adj_97 = {};
    wp::float32 adj_98 = {};
    wp::float64 adj_99 = {};
    wp::float64 adj_100 = {};
    bool adj_101 = {};
    wp::int32 adj_102 = {};
    wp::int32 adj_103 = {};
    wp::int32 adj_104 = {};
    wp::float32 adj_105 = {};
    wp::float32 adj_106 = {};
    wp::float32 adj_107 = {};
    wp::float64 adj_108 = {};
    wp::float64 adj_109 = {};
    bool adj_110 = {};
    wp::int32 adj_111 = {};
    wp::int32 adj_112 = {};
    wp::int32 adj_113 = {};
    wp::float32 adj_114 = {};
    wp::float32 adj_115 = {};
    wp::float32 adj_116 = {};
    wp::float64 adj_117 = {};
    wp::float64 adj_118 = {};
    bool adj_119 = {};
    wp::int32 adj_120 = {};
    wp::int32 adj_121 = {};
    wp::int32 adj_122 = {};
    wp::float32 adj_123 = {};
    wp::float32 adj_124 = {};
    wp::float32 adj_125 = {};
    wp::float64 adj_126 = {};
    wp::float64 adj_127 = {};
    bool adj_128 = {};
    wp::int32 adj_129 = {};
    wp::int32 adj_130 = {};
    wp::int32 adj_131 = {};
    wp::float32 adj_132 = {};
    wp::float32 adj_133 = {};
    wp::float32 adj_134 = {};
    wp::float64 adj_135 = {};
    wp::float64 adj_136 = {};
    bool adj_137 = {};
    wp::int32 adj_138 = {};
    wp::int32 adj_139 = {};
    wp::int32 adj_140 = {};
    wp::float32 adj_141 = {};
    wp::float32 adj_142 = {};
    wp::float32 adj_143 = {};
    wp::float64 adj_144 = {};
    wp::float64 adj_145 = {};
    bool adj_146 = {};
    wp::int32 adj_147 = {};
    wp::int32 adj_148 = {};
    wp::range_t adj_149 = {};
    wp::int32 adj_150 = {};
    wp::int32 adj_151 = {};
    wp::vec_t<8, wp::float64> adj_152 = {};
    wp::int32 adj_153 = {};
    wp::float64 adj_154 = {};
    wp::float64 adj_155 = {};
    wp::int32 adj_156 = {};
    wp::float64 adj_157 = {};
    wp::int32 adj_158 = {};
    wp::float64 adj_159 = {};
    wp::float64 adj_160 = {};
    wp::int32 adj_161 = {};
    wp::float64 adj_162 = {};
    wp::int32 adj_163 = {};
    wp::float64 adj_164 = {};
    wp::float64 adj_165 = {};
    wp::int32 adj_166 = {};
    wp::float64 adj_167 = {};
    wp::int32 adj_168 = {};
    wp::float64 adj_169 = {};
    wp::float64 adj_170 = {};
    wp::int32 adj_171 = {};
    wp::float64 adj_172 = {};
    wp::int32 adj_173 = {};
    wp::float64 adj_174 = {};
    wp::float64 adj_175 = {};
    wp::int32 adj_176 = {};
    wp::float64 adj_177 = {};
    wp::int32 adj_178 = {};
    wp::float64 adj_179 = {};
    wp::float64 adj_180 = {};
    wp::int32 adj_181 = {};
    wp::float64 adj_182 = {};
    wp::int32 adj_183 = {};
    wp::float64 adj_184 = {};
    wp::float64 adj_185 = {};
    wp::int32 adj_186 = {};
    wp::float64 adj_187 = {};
    wp::int32 adj_188 = {};
    wp::float64 adj_189 = {};
    wp::float64 adj_190 = {};
    wp::int32 adj_191 = {};
    wp::float64 adj_192 = {};
    //---------
    // forward
    // def fill_series(series: wp.array3d(dtype=wp.float64), samples: wp.array2d(dtype=sample_vector),       <L 233>
    // last = SAMPLES - 1  # the sample row of theta = 1                                      <L 238>
    var_2 = wp::sub(var_0, var_1);
    // store_series(series, r, last, z, max_order, False)                                     <L 239>
    store_series_0(var_series, var_r, var_2, var_z, var_max_order, var_3);
    // m = max_order                                                                          <L 240>
    var_4 = wp::copy(var_max_order);
    // kept = wp.float64(0.0)                                                                 <L 241>
    var_5 = 0.0;
    // for n in range(max_order + 1):                                                         <L 242>
    var_7 = wp::add(var_max_order, var_6);
    var_8 = wp::range(var_7);
    // order[r] = m                                                                           <L 247>
    // wp::array_store(var_order, var_r, var_4);
    // scale = wp.float64(2.0) / spectral_radius * (wp.float64(1.0) + wp.float64(4.0) * tolerance)       <L 252>
    var_19 = 2.0;
    var_20 = wp::div(var_19, var_spectral_radius);
    var_21 = 1.0;
    var_22 = 4.0;
    var_23 = wp::mul(var_22, var_tolerance);
    var_24 = wp::add(var_21, var_23);
    var_25 = wp::mul(var_20, var_24);
    // f0 = series[r, last, 0]                                                                <L 253>
    var_27 = wp::address(var_series, var_r, var_2, var_26);
    var_30 = wp::load(var_27, var_series, var_29);
    var_28 = wp::copy(var_30);
    // f1 = wp.float64(0.5) * series[r, last, 1]                                              <L 254>
    var_31 = 0.5;
    var_33 = wp::address(var_series, var_r, var_2, var_32);
    var_36 = wp::load(var_33, var_series, var_35);
    var_34 = wp::mul(var_31, var_36);
    // previous = z * (f0 + f1)                                                               <L 255>
    var_37 = wp::add(var_28, var_34);
    var_38 = wp::mul(var_z, var_37);
    // series[r, DHAT_ROW, 0] = scale * previous                                              <L 256>
    var_39 = wp::mul(var_25, var_38);
    // wp::array_store(var_series, var_r, var_40, var_41, var_39);
    // if m >= 1:                                                                             <L 257>
    var_43 = (var_4 >= var_42);
    if (var_43) {
        // current = previous + f0 - wp.float64(1.0)                                          <L 258>
        var_44 = wp::add(var_38, var_28);
        var_45 = 1.0;
        var_46 = wp::sub(var_44, var_45);
        // series[r, DHAT_ROW, 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))       <L 259>
        var_47 = 2.0;
        var_48 = wp::mul(var_25, var_47);
        var_49 = 0.0;
        var_50 = wp::max(var_46, var_49);
        var_51 = wp::mul(var_48, var_50);
        // wp::array_store(var_series, var_r, var_40, var_52, var_51);
        // for n in range(1, m):                                                              <L 260>
        var_54 = wp::range(var_53, var_4);
    }
    var_74 = wp::where(var_43, var_55, var_9);
    // for j in range(SAMPLES):                                                               <L 265>
    // store_series(series, r, j, z * wp.float64(float(j + 1) / float(SAMPLES)), m, True)       <L 266>
    var_77 = wp::add(var_75, var_76);
    var_78 = wp::float(var_77);
    var_79 = wp::float(var_0);
    var_80 = wp::div(var_78, var_79);
    var_81 = wp::float64(var_80);
    var_82 = wp::mul(var_z, var_81);
    store_series_0(var_series, var_r, var_75, var_82, var_4, var_83);
    var_86 = wp::add(var_84, var_85);
    var_87 = wp::float(var_86);
    var_88 = wp::float(var_0);
    var_89 = wp::div(var_87, var_88);
    var_90 = wp::float64(var_89);
    var_91 = wp::mul(var_z, var_90);
    store_series_0(var_series, var_r, var_84, var_91, var_4, var_92);
    var_95 = wp::add(var_93, var_94);
    var_96 = wp::float(var_95);
    var_97 = wp::float(var_0);
    var_98 = wp::div(var_96, var_97);
    var_99 = wp::float64(var_98);
    var_100 = wp::mul(var_z, var_99);
    store_series_0(var_series, var_r, var_93, var_100, var_4, var_101);
    var_104 = wp::add(var_102, var_103);
    var_105 = wp::float(var_104);
    var_106 = wp::float(var_0);
    var_107 = wp::div(var_105, var_106);
    var_108 = wp::float64(var_107);
    var_109 = wp::mul(var_z, var_108);
    store_series_0(var_series, var_r, var_102, var_109, var_4, var_110);
    var_113 = wp::add(var_111, var_112);
    var_114 = wp::float(var_113);
    var_115 = wp::float(var_0);
    var_116 = wp::div(var_114, var_115);
    var_117 = wp::float64(var_116);
    var_118 = wp::mul(var_z, var_117);
    store_series_0(var_series, var_r, var_111, var_118, var_4, var_119);
    var_122 = wp::add(var_120, var_121);
    var_123 = wp::float(var_122);
    var_124 = wp::float(var_0);
    var_125 = wp::div(var_123, var_124);
    var_126 = wp::float64(var_125);
    var_127 = wp::mul(var_z, var_126);
    store_series_0(var_series, var_r, var_120, var_127, var_4, var_128);
    var_131 = wp::add(var_129, var_130);
    var_132 = wp::float(var_131);
    var_133 = wp::float(var_0);
    var_134 = wp::div(var_132, var_133);
    var_135 = wp::float64(var_134);
    var_136 = wp::mul(var_z, var_135);
    store_series_0(var_series, var_r, var_129, var_136, var_4, var_137);
    var_140 = wp::add(var_138, var_139);
    var_141 = wp::float(var_140);
    var_142 = wp::float(var_0);
    var_143 = wp::div(var_141, var_142);
    var_144 = wp::float64(var_143);
    var_145 = wp::mul(var_z, var_144);
    store_series_0(var_series, var_r, var_138, var_145, var_4, var_146);
    // for n in range(m + 1):                                                                 <L 267>
    var_148 = wp::add(var_4, var_147);
    var_149 = wp::range(var_148);
    var_150 = wp::copy(var_138);
    // return m                                                                               <L 272>
    goto label6;
    //---------
    // reverse
    label6:;
    adj_4 += adj_ret;
    // adj: return m                                                                          <L 272>
    var_149 = wp::iter_reverse(var_149);
    start_for_4:;
        if (iter_cmp(var_149) == 0) goto end_for_4;
        var_151 = wp::iter_next(var_149);
    	adj_152 = {};
    	adj_153 = {};
    	adj_154 = {};
    	adj_155 = {};
    	adj_156 = {};
    	adj_157 = {};
    	adj_158 = {};
    	adj_159 = {};
    	adj_160 = {};
    	adj_161 = {};
    	adj_162 = {};
    	adj_163 = {};
    	adj_164 = {};
    	adj_165 = {};
    	adj_166 = {};
    	adj_167 = {};
    	adj_168 = {};
    	adj_169 = {};
    	adj_170 = {};
    	adj_171 = {};
    	adj_172 = {};
    	adj_173 = {};
    	adj_174 = {};
    	adj_175 = {};
    	adj_176 = {};
    	adj_177 = {};
    	adj_178 = {};
    	adj_179 = {};
    	adj_180 = {};
    	adj_181 = {};
    	adj_182 = {};
    	adj_183 = {};
    	adj_184 = {};
    	adj_185 = {};
    	adj_186 = {};
    	adj_187 = {};
    	adj_188 = {};
    	adj_189 = {};
    	adj_190 = {};
    	adj_191 = {};
    	adj_192 = {};
        // packed = sample_vector()                                                           <L 268>
        var_152 = wp::vec_t<8, wp::float64>();
        // for j in range(SAMPLES):                                                           <L 269>
        // packed[j] = series[r, j, n]                                                        <L 270>
        var_154 = wp::address(var_series, var_r, var_153, var_151);
        var_157 = wp::load(var_154, var_series, var_156);
        var_155 = wp::copy(var_157);
        wp::assign_inplace(var_152, var_153, var_155);
        var_159 = wp::address(var_series, var_r, var_158, var_151);
        var_162 = wp::load(var_159, var_series, var_161);
        var_160 = wp::copy(var_162);
        wp::assign_inplace(var_152, var_158, var_160);
        var_164 = wp::address(var_series, var_r, var_163, var_151);
        var_167 = wp::load(var_164, var_series, var_166);
        var_165 = wp::copy(var_167);
        wp::assign_inplace(var_152, var_163, var_165);
        var_169 = wp::address(var_series, var_r, var_168, var_151);
        var_172 = wp::load(var_169, var_series, var_171);
        var_170 = wp::copy(var_172);
        wp::assign_inplace(var_152, var_168, var_170);
        var_174 = wp::address(var_series, var_r, var_173, var_151);
        var_177 = wp::load(var_174, var_series, var_176);
        var_175 = wp::copy(var_177);
        wp::assign_inplace(var_152, var_173, var_175);
        var_179 = wp::address(var_series, var_r, var_178, var_151);
        var_182 = wp::load(var_179, var_series, var_181);
        var_180 = wp::copy(var_182);
        wp::assign_inplace(var_152, var_178, var_180);
        var_184 = wp::address(var_series, var_r, var_183, var_151);
        var_187 = wp::load(var_184, var_series, var_186);
        var_185 = wp::copy(var_187);
        wp::assign_inplace(var_152, var_183, var_185);
        var_189 = wp::address(var_series, var_r, var_188, var_151);
        var_192 = wp::load(var_189, var_series, var_191);
        var_190 = wp::copy(var_192);
        wp::assign_inplace(var_152, var_188, var_190);
        // samples[r, n] = packed                                                             <L 271>
        // wp::array_store(var_samples, var_r, var_151, var_152);
        wp::assign(var_150, var_188);
        wp::adj_assign(var_150, var_188, adj_150, adj_188);
        wp::adj_array_store(var_samples, var_r, var_151, var_152, adj_samples, adj_r, adj_151, adj_152);
        // adj: samples[r, n] = packed                                                        <L 271>
        wp::adj_assign_inplace(var_152, var_188, var_190, adj_152, adj_188, adj_190);
        wp::adj_copy(var_192, adj_189, adj_190);
        wp::adj_address(var_series, var_r, var_188, var_151, adj_series, adj_r, adj_188, adj_151, adj_189);
        wp::adj_assign_inplace(var_152, var_183, var_185, adj_152, adj_183, adj_185);
        wp::adj_copy(var_187, adj_184, adj_185);
        wp::adj_address(var_series, var_r, var_183, var_151, adj_series, adj_r, adj_183, adj_151, adj_184);
        wp::adj_assign_inplace(var_152, var_178, var_180, adj_152, adj_178, adj_180);
        wp::adj_copy(var_182, adj_179, adj_180);
        wp::adj_address(var_series, var_r, var_178, var_151, adj_series, adj_r, adj_178, adj_151, adj_179);
        wp::adj_assign_inplace(var_152, var_173, var_175, adj_152, adj_173, adj_175);
        wp::adj_copy(var_177, adj_174, adj_175);
        wp::adj_address(var_series, var_r, var_173, var_151, adj_series, adj_r, adj_173, adj_151, adj_174);
        wp::adj_assign_inplace(var_152, var_168, var_170, adj_152, adj_168, adj_170);
        wp::adj_copy(var_172, adj_169, adj_170);
        wp::adj_address(var_series, var_r, var_168, var_151, adj_series, adj_r, adj_168, adj_151, adj_169);
        wp::adj_assign_inplace(var_152, var_163, var_165, adj_152, adj_163, adj_165);
        wp::adj_copy(var_167, adj_164, adj_165);
        wp::adj_address(var_series, var_r, var_163, var_151, adj_series, adj_r, adj_163, adj_151, adj_164);
        wp::adj_assign_inplace(var_152, var_158, var_160, adj_152, adj_158, adj_160);
        wp::adj_copy(var_162, adj_159, adj_160);
        wp::adj_address(var_series, var_r, var_158, var_151, adj_series, adj_r, adj_158, adj_151, adj_159);
        wp::adj_assign_inplace(var_152, var_153, var_155, adj_152, adj_153, adj_155);
        wp::adj_copy(var_157, adj_154, adj_155);
        wp::adj_address(var_series, var_r, var_153, var_151, adj_series, adj_r, adj_153, adj_151, adj_154);
        // adj: packed[j] = series[r, j, n]                                                   <L 270>
        // adj: for j in range(SAMPLES):                                                      <L 269>
        // adj: packed = sample_vector()                                                      <L 268>
    	goto start_for_4;
    end_for_4:;
    wp::adj_copy(var_138, adj_138, adj_150);
    wp::adj_add(var_4, var_147, adj_4, adj_147, adj_148);
    // adj: for n in range(m + 1):                                                            <L 267>
    adj_store_series_0(var_series, var_r, var_138, var_145, var_4, var_146, adj_series, adj_r, adj_138, adj_145, adj_4, adj_146);
    wp::adj_mul(var_z, var_144, adj_z, adj_144, adj_145);
    wp::adj_float64(var_143, adj_143, adj_144);
    wp::adj_div(var_141, var_142, var_143, adj_141, adj_142, adj_143);
    wp::adj_float(var_0, adj_0, adj_142);
    wp::adj_float(var_140, adj_140, adj_141);
    wp::adj_add(var_138, var_139, adj_138, adj_139, adj_140);
    adj_store_series_0(var_series, var_r, var_129, var_136, var_4, var_137, adj_series, adj_r, adj_129, adj_136, adj_4, adj_137);
    wp::adj_mul(var_z, var_135, adj_z, adj_135, adj_136);
    wp::adj_float64(var_134, adj_134, adj_135);
    wp::adj_div(var_132, var_133, var_134, adj_132, adj_133, adj_134);
    wp::adj_float(var_0, adj_0, adj_133);
    wp::adj_float(var_131, adj_131, adj_132);
    wp::adj_add(var_129, var_130, adj_129, adj_130, adj_131);
    adj_store_series_0(var_series, var_r, var_120, var_127, var_4, var_128, adj_series, adj_r, adj_120, adj_127, adj_4, adj_128);
    wp::adj_mul(var_z, var_126, adj_z, adj_126, adj_127);
    wp::adj_float64(var_125, adj_125, adj_126);
    wp::adj_div(var_123, var_124, var_125, adj_123, adj_124, adj_125);
    wp::adj_float(var_0, adj_0, adj_124);
    wp::adj_float(var_122, adj_122, adj_123);
    wp::adj_add(var_120, var_121, adj_120, adj_121, adj_122);
    adj_store_series_0(var_series, var_r, var_111, var_118, var_4, var_119, adj_series, adj_r, adj_111, adj_118, adj_4, adj_119);
    wp::adj_mul(var_z, var_117, adj_z, adj_117, adj_118);
    wp::adj_float64(var_116, adj_116, adj_117);
    wp::adj_div(var_114, var_115, var_116, adj_114, adj_115, adj_116);
    wp::adj_float(var_0, adj_0, adj_115);
    wp::adj_float(var_113, adj_113, adj_114);
    wp::adj_add(var_111, var_112, adj_111, adj_112, adj_113);
    adj_store_series_0(var_series, var_r, var_102, var_109, var_4, var_110, adj_series, adj_r, adj_102, adj_109, adj_4, adj_110);
    wp::adj_mul(var_z, var_108, adj_z, adj_108, adj_109);
    wp::adj_float64(var_107, adj_107, adj_108);
    wp::adj_div(var_105, var_106, var_107, adj_105, adj_106, adj_107);
    wp::adj_float(var_0, adj_0, adj_106);
    wp::adj_float(var_104, adj_104, adj_105);
    wp::adj_add(var_102, var_103, adj_102, adj_103, adj_104);
    adj_store_series_0(var_series, var_r, var_93, var_100, var_4, var_101, adj_series, adj_r, adj_93, adj_100, adj_4, adj_101);
    wp::adj_mul(var_z, var_99, adj_z, adj_99, adj_100);
    wp::adj_float64(var_98, adj_98, adj_99);
    wp::adj_div(var_96, var_97, var_98, adj_96, adj_97, adj_98);
    wp::adj_float(var_0, adj_0, adj_97);
    wp::adj_float(var_95, adj_95, adj_96);
    wp::adj_add(var_93, var_94, adj_93, adj_94, adj_95);
    adj_store_series_0(var_series, var_r, var_84, var_91, var_4, var_92, adj_series, adj_r, adj_84, adj_91, adj_4, adj_92);
    wp::adj_mul(var_z, var_90, adj_z, adj_90, adj_91);
    wp::adj_float64(var_89, adj_89, adj_90);
    wp::adj_div(var_87, var_88, var_89, adj_87, adj_88, adj_89);
    wp::adj_float(var_0, adj_0, adj_88);
    wp::adj_float(var_86, adj_86, adj_87);
    wp::adj_add(var_84, var_85, adj_84, adj_85, adj_86);
    adj_store_series_0(var_series, var_r, var_75, var_82, var_4, var_83, adj_series, adj_r, adj_75, adj_82, adj_4, adj_83);
    wp::adj_mul(var_z, var_81, adj_z, adj_81, adj_82);
    wp::adj_float64(var_80, adj_80, adj_81);
    wp::adj_div(var_78, var_79, var_80, adj_78, adj_79, adj_80);
    wp::adj_float(var_0, adj_0, adj_79);
    wp::adj_float(var_77, adj_77, adj_78);
    wp::adj_add(var_75, var_76, adj_75, adj_76, adj_77);
    // adj: store_series(series, r, j, z * wp.float64(float(j + 1) / float(SAMPLES)), m, True)  <L 266>
    // adj: for j in range(SAMPLES):                                                          <L 265>
    wp::adj_where(var_43, var_55, var_9, adj_43, adj_55, adj_9, adj_74);
    if (var_43) {
        var_54 = wp::iter_reverse(var_54);
        start_for_2:;
            if (iter_cmp(var_54) == 0) goto end_for_2;
            var_55 = wp::iter_next(var_54);
        	adj_56 = {};
        	adj_57 = {};
        	adj_58 = {};
        	adj_59 = {};
        	adj_60 = {};
        	adj_61 = {};
        	adj_62 = {};
        	adj_63 = {};
        	adj_64 = {};
        	adj_65 = {};
        	adj_66 = {};
        	adj_67 = {};
        	adj_68 = {};
        	adj_69 = {};
        	adj_70 = {};
        	adj_71 = {};
        	adj_72 = {};
        	adj_73 = {};
            // following = wp.float64(2.0) * (wp.float64(0.5) * series[r, last, n] + current) - previous       <L 261>
            var_56 = 2.0;
            var_57 = 0.5;
            var_58 = wp::address(var_series, var_r, var_2, var_55);
            var_61 = wp::load(var_58, var_series, var_60);
            var_59 = wp::mul(var_57, var_61);
            var_62 = wp::add(var_59, var_46);
            var_63 = wp::mul(var_56, var_62);
            var_64 = wp::sub(var_63, var_38);
            // previous = current                                                             <L 262>
            var_65 = wp::copy(var_46);
            // current = following                                                            <L 263>
            var_66 = wp::copy(var_64);
            // series[r, DHAT_ROW, n + 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))       <L 264>
            var_67 = 2.0;
            var_68 = wp::mul(var_25, var_67);
            var_69 = 0.0;
            var_70 = wp::max(var_66, var_69);
            var_71 = wp::mul(var_68, var_70);
            var_73 = wp::add(var_55, var_72);
            // wp::array_store(var_series, var_r, var_40, var_73, var_71);
            wp::assign(var_38, var_65);
            wp::assign(var_46, var_66);
            wp::adj_assign(var_46, var_66, adj_46, adj_66);
            wp::adj_assign(var_38, var_65, adj_38, adj_65);
            wp::adj_array_store(var_series, var_r, var_40, var_73, var_71, adj_series, adj_r, adj_40, adj_73, adj_71);
            wp::adj_add(var_55, var_72, adj_55, adj_72, adj_73);
            wp::adj_mul(var_68, var_70, adj_68, adj_70, adj_71);
            wp::adj_max(var_66, var_69, adj_66, adj_69, adj_70);
            wp::adj_mul(var_25, var_67, adj_25, adj_67, adj_68);
            // adj: series[r, DHAT_ROW, n + 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))  <L 264>
            wp::adj_copy(var_64, adj_64, adj_66);
            // adj: current = following                                                       <L 263>
            wp::adj_copy(var_46, adj_46, adj_65);
            // adj: previous = current                                                        <L 262>
            wp::adj_sub(var_63, var_38, adj_63, adj_38, adj_64);
            wp::adj_mul(var_56, var_62, adj_56, adj_62, adj_63);
            wp::adj_add(var_59, var_46, adj_59, adj_46, adj_62);
            wp::adj_mul(var_57, var_61, adj_57, adj_58, adj_59);
            wp::adj_address(var_series, var_r, var_2, var_55, adj_series, adj_r, adj_2, adj_55, adj_58);
            // adj: following = wp.float64(2.0) * (wp.float64(0.5) * series[r, last, n] + current) - previous  <L 261>
        	goto start_for_2;
        end_for_2:;
        // adj: for n in range(1, m):                                                         <L 260>
        wp::adj_array_store(var_series, var_r, var_40, var_52, var_51, adj_series, adj_r, adj_40, adj_52, adj_51);
        wp::adj_mul(var_48, var_50, adj_48, adj_50, adj_51);
        wp::adj_max(var_46, var_49, adj_46, adj_49, adj_50);
        wp::adj_mul(var_25, var_47, adj_25, adj_47, adj_48);
        // adj: series[r, DHAT_ROW, 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))  <L 259>
        wp::adj_sub(var_44, var_45, adj_44, adj_45, adj_46);
        wp::adj_add(var_38, var_28, adj_38, adj_28, adj_44);
        // adj: current = previous + f0 - wp.float64(1.0)                                     <L 258>
    }
    // adj: if m >= 1:                                                                        <L 257>
    wp::adj_array_store(var_series, var_r, var_40, var_41, var_39, adj_series, adj_r, adj_40, adj_41, adj_39);
    wp::adj_mul(var_25, var_38, adj_25, adj_38, adj_39);
    // adj: series[r, DHAT_ROW, 0] = scale * previous                                         <L 256>
    wp::adj_mul(var_z, var_37, adj_z, adj_37, adj_38);
    wp::adj_add(var_28, var_34, adj_28, adj_34, adj_37);
    // adj: previous = z * (f0 + f1)                                                          <L 255>
    wp::adj_mul(var_31, var_36, adj_31, adj_33, adj_34);
    wp::adj_address(var_series, var_r, var_2, var_32, adj_series, adj_r, adj_2, adj_32, adj_33);
    // adj: f1 = wp.float64(0.5) * series[r, last, 1]                                         <L 254>
    wp::adj_copy(var_30, adj_27, adj_28);
    wp::adj_address(var_series, var_r, var_2, var_26, adj_series, adj_r, adj_2, adj_26, adj_27);
    // adj: f0 = series[r, last, 0]                                                           <L 253>
    wp::adj_mul(var_20, var_24, adj_20, adj_24, adj_25);
    wp::adj_add(var_21, var_23, adj_21, adj_23, adj_24);
    wp::adj_mul(var_22, var_tolerance, adj_22, adj_tolerance, adj_23);
    wp::adj_div(var_19, var_spectral_radius, var_20, adj_19, adj_spectral_radius, adj_20);
    // adj: scale = wp.float64(2.0) / spectral_radius * (wp.float64(1.0) + wp.float64(4.0) * tolerance)  <L 252>
    wp::adj_array_store(var_order, var_r, var_4, adj_order, adj_r, adj_4);
    // adj: order[r] = m                                                                      <L 247>
    var_8 = wp::iter_reverse(var_8);
    start_for_0:;
        if (iter_cmp(var_8) == 0) goto end_for_0;
        var_9 = wp::iter_next(var_8);
    	adj_10 = {};
    	adj_11 = {};
    	adj_12 = {};
    	adj_13 = {};
    	adj_14 = {};
    	adj_15 = {};
    	adj_16 = {};
    	adj_17 = {};
    	adj_18 = {};
        // kept += series[r, last, n]                                                         <L 243>
        var_10 = wp::address(var_series, var_r, var_2, var_9);
        var_13 = wp::load(var_10, var_series, var_12);
        var_11 = wp::add(var_5, var_13);
        // if wp.float64(1.0) - kept < tolerance:                                             <L 244>
        var_14 = 1.0;
        var_15 = wp::sub(var_14, var_11);
        var_16 = (var_15 < var_tolerance);
        if (var_16) {
            // m = n                                                                          <L 245>
            var_17 = wp::copy(var_9);
            // break                                                                          <L 246>
            wp::assign(var_4, var_17);
            wp::assign(var_5, var_11);
            goto end_for_0;
        }
        var_18 = wp::where(var_16, var_5, var_11);
        wp::assign(var_5, var_18);
        wp::adj_assign(var_5, var_18, adj_5, adj_18);
        wp::adj_where(var_16, var_5, var_11, adj_16, adj_5, adj_11, adj_18);
        if (var_16) {
            wp::adj_assign(var_5, var_11, adj_5, adj_11);
            wp::adj_assign(var_4, var_17, adj_4, adj_17);
            // adj: break                                                                     <L 246>
            wp::adj_copy(var_9, adj_9, adj_17);
            // adj: m = n                                                                     <L 245>
        }
        wp::adj_sub(var_14, var_11, adj_14, adj_11, adj_15);
        // adj: if wp.float64(1.0) - kept < tolerance:                                        <L 244>
        wp::adj_add(var_5, var_13, adj_5, adj_10, adj_11);
        wp::adj_address(var_series, var_r, var_2, var_9, adj_series, adj_r, adj_2, adj_9, adj_10);
        // adj: kept += series[r, last, n]                                                    <L 243>
    	goto start_for_0;
    end_for_0:;
    wp::adj_add(var_max_order, var_6, adj_max_order, adj_6, adj_7);
    // adj: for n in range(max_order + 1):                                                    <L 242>
    // adj: kept = wp.float64(0.0)                                                            <L 241>
    wp::adj_copy(var_max_order, adj_max_order, adj_4);
    // adj: m = max_order                                                                     <L 240>
    adj_store_series_0(var_series, var_r, var_2, var_z, var_max_order, var_3, adj_series, adj_r, adj_2, adj_z, adj_max_order, adj_3);
    // adj: store_series(series, r, last, z, max_order, False)                                <L 239>
    wp::adj_sub(var_0, var_1, adj_0, adj_1, adj_2);
    // adj: last = SAMPLES - 1  # the sample row of theta = 1                                 <L 238>
    // adj: def fill_series(series: wp.array3d(dtype=wp.float64), samples: wp.array2d(dtype=sample_vector),  <L 233>
    return;
}

struct wp_args__fill_9c6f87a3 {
    wp::array_t<wp::float64> zs;
    wp::float64 spectral_radius;
    wp::float64 tolerance;
    wp::array_t<wp::float64> series;
    wp::array_t<wp::vec_t<8, wp::float64>> samples;
    wp::array_t<wp::int32> order;
};


template <bool wp_linear_contiguous>
static void _fill_9c6f87a3_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__fill_9c6f87a3 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float64> var_zs = _wp_args->zs;
    wp::float64 var_spectral_radius = _wp_args->spectral_radius;
    wp::float64 var_tolerance = _wp_args->tolerance;
    wp::array_t<wp::float64> var_series = _wp_args->series;
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples = _wp_args->samples;
    wp::array_t<wp::int32> var_order = _wp_args->order;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::float64* var_1;
    const wp::int32 var_2 = 24;
    const wp::int32 var_3 = 24;
    wp::int32 var_4;
    const wp::int32 var_5 = 1;
    wp::float64 var_6;
    //---------
    // forward
    // def _fill(zs: wp.array(dtype=wp.float64), spectral_radius: wp.float64, tolerance: wp.float64,       <L 34>
    // k = wp.tid()                                                                           <L 37>
    var_0 = builtin_tid1d();
    // chebyshev.fill_series(series, samples, order, k, zs[k], spectral_radius, chebyshev.MAX_ORDER, tolerance)       <L 38>
    var_1 = wp::address(var_zs, var_0);
    var_6 = wp::load(var_1, var_zs, var_5);
    var_4 = fill_series_0(var_series, var_samples, var_order, var_0, var_6, var_spectral_radius, var_3, var_tolerance);
}



template <bool wp_linear_contiguous>
static void _fill_9c6f87a3_cpu_kernel_backward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__fill_9c6f87a3 *_wp_args,
    wp_args__fill_9c6f87a3 *_wp_adj_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float64> var_zs = _wp_args->zs;
    wp::float64 var_spectral_radius = _wp_args->spectral_radius;
    wp::float64 var_tolerance = _wp_args->tolerance;
    wp::array_t<wp::float64> var_series = _wp_args->series;
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples = _wp_args->samples;
    wp::array_t<wp::int32> var_order = _wp_args->order;
    wp::array_t<wp::float64> adj_zs = _wp_adj_args->zs;
    wp::float64 adj_spectral_radius = _wp_adj_args->spectral_radius;
    wp::float64 adj_tolerance = _wp_adj_args->tolerance;
    wp::array_t<wp::float64> adj_series = _wp_adj_args->series;
    wp::array_t<wp::vec_t<8, wp::float64>> adj_samples = _wp_adj_args->samples;
    wp::array_t<wp::int32> adj_order = _wp_adj_args->order;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::float64* var_1;
    const wp::int32 var_2 = 24;
    const wp::int32 var_3 = 24;
    wp::int32 var_4;
    const wp::int32 var_5 = 1;
    wp::float64 var_6;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::float64 adj_1 = {};
    wp::int32 adj_2 = {};
    wp::int32 adj_3 = {};
    wp::int32 adj_4 = {};
    wp::int32 adj_5 = {};
    wp::float64 adj_6 = {};
    //---------
    // forward
    // def _fill(zs: wp.array(dtype=wp.float64), spectral_radius: wp.float64, tolerance: wp.float64,       <L 34>
    // k = wp.tid()                                                                           <L 37>
    var_0 = builtin_tid1d();
    // chebyshev.fill_series(series, samples, order, k, zs[k], spectral_radius, chebyshev.MAX_ORDER, tolerance)       <L 38>
    var_1 = wp::address(var_zs, var_0);
    var_6 = wp::load(var_1, var_zs, var_5);
    var_4 = fill_series_0(var_series, var_samples, var_order, var_0, var_6, var_spectral_radius, var_3, var_tolerance);
    //---------
    // reverse
    adj_fill_series_0(var_series, var_samples, var_order, var_0, var_6, var_spectral_radius, var_3, var_tolerance, adj_series, adj_samples, adj_order, adj_0, adj_1, adj_spectral_radius, adj_3, adj_tolerance, adj_4);
    wp::adj_address(var_zs, var_0, adj_zs, adj_0, adj_1);
    // adj: chebyshev.fill_series(series, samples, order, k, zs[k], spectral_radius, chebyshev.MAX_ORDER, tolerance)  <L 38>
    // adj: k = wp.tid()                                                                      <L 37>
    // adj: def _fill(zs: wp.array(dtype=wp.float64), spectral_radius: wp.float64, tolerance: wp.float64,  <L 34>
    return;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _fill_9c6f87a3_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__fill_9c6f87a3 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _fill_9c6f87a3_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _fill_9c6f87a3_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _fill_9c6f87a3_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__fill_9c6f87a3 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _fill_9c6f87a3_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _fill_9c6f87a3_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__fill_9c6f87a3 *_wp_args)
{
    _fill_9c6f87a3_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _fill_9c6f87a3_cpu_backward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__fill_9c6f87a3 *_wp_args,
    wp_args__fill_9c6f87a3 *_wp_adj_args)
{
    // Hoist both primal and adjoint descriptors out of the task loop.
    const auto bounds = *dim;
    auto args = *_wp_args;
    auto adj_args = *_wp_adj_args;
    if constexpr (wp_linear_contiguous)
    {
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _fill_9c6f87a3_cpu_kernel_backward<wp_linear_contiguous>(
                bounds, (size_t)task_index, &args, &adj_args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _fill_9c6f87a3_cpu_kernel_backward<wp_linear_contiguous>(
                bounds, task_index, &args, &adj_args);
        }
    }
}

static WP_FORCEINLINE void _fill_9c6f87a3_cpu_backward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__fill_9c6f87a3 *_wp_args,
    wp_args__fill_9c6f87a3 *_wp_adj_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _fill_9c6f87a3_cpu_backward_tasks<false>(dim, _wp_args, _wp_adj_args);
}

extern "C" {

WP_API void _fill_9c6f87a3_cpu_backward(
    wp::launch_bounds_t<1> *dim,
    wp_args__fill_9c6f87a3 *_wp_args,
    wp_args__fill_9c6f87a3 *_wp_adj_args)
{
    _fill_9c6f87a3_cpu_backward_dispatch(dim, _wp_args, _wp_adj_args);
}

} // extern C

struct wp_args__tables_d35f7543 {
    wp::array_t<wp::float64> xs;
    wp::int32 m;
    wp::int32 normalised;
    wp::array_t<wp::float64> series;
};


template <bool wp_linear_contiguous>
static void _tables_d35f7543_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__tables_d35f7543 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float64> var_xs = _wp_args->xs;
    wp::int32 var_m = _wp_args->m;
    wp::int32 var_normalised = _wp_args->normalised;
    wp::array_t<wp::float64> var_series = _wp_args->series;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    wp::float64* var_2;
    const wp::int32 var_3 = 0;
    bool var_4;
    const wp::int32 var_5 = 1;
    wp::float64 var_6;
    //---------
    // forward
    // def _tables(xs: wp.array(dtype=wp.float64), m: int, normalised: int, series: wp.array3d(dtype=wp.float64)):       <L 28>
    // k = wp.tid()                                                                           <L 29>
    var_0 = builtin_tid1d();
    // chebyshev.store_series(series, k, 0, xs[k], m, normalised != 0)                        <L 30>
    var_2 = wp::address(var_xs, var_0);
    var_4 = (var_normalised != var_3);
    var_6 = wp::load(var_2, var_xs, var_5);
    store_series_0(var_series, var_0, var_1, var_6, var_m, var_4);
}



template <bool wp_linear_contiguous>
static void _tables_d35f7543_cpu_kernel_backward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__tables_d35f7543 *_wp_args,
    wp_args__tables_d35f7543 *_wp_adj_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float64> var_xs = _wp_args->xs;
    wp::int32 var_m = _wp_args->m;
    wp::int32 var_normalised = _wp_args->normalised;
    wp::array_t<wp::float64> var_series = _wp_args->series;
    wp::array_t<wp::float64> adj_xs = _wp_adj_args->xs;
    wp::int32 adj_m = _wp_adj_args->m;
    wp::int32 adj_normalised = _wp_adj_args->normalised;
    wp::array_t<wp::float64> adj_series = _wp_adj_args->series;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    wp::float64* var_2;
    const wp::int32 var_3 = 0;
    bool var_4;
    const wp::int32 var_5 = 1;
    wp::float64 var_6;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::float64 adj_2 = {};
    wp::int32 adj_3 = {};
    bool adj_4 = {};
    wp::int32 adj_5 = {};
    wp::float64 adj_6 = {};
    //---------
    // forward
    // def _tables(xs: wp.array(dtype=wp.float64), m: int, normalised: int, series: wp.array3d(dtype=wp.float64)):       <L 28>
    // k = wp.tid()                                                                           <L 29>
    var_0 = builtin_tid1d();
    // chebyshev.store_series(series, k, 0, xs[k], m, normalised != 0)                        <L 30>
    var_2 = wp::address(var_xs, var_0);
    var_4 = (var_normalised != var_3);
    var_6 = wp::load(var_2, var_xs, var_5);
    store_series_0(var_series, var_0, var_1, var_6, var_m, var_4);
    //---------
    // reverse
    adj_store_series_0(var_series, var_0, var_1, var_6, var_m, var_4, adj_series, adj_0, adj_1, adj_2, adj_m, adj_4);
    wp::adj_address(var_xs, var_0, adj_xs, adj_0, adj_2);
    // adj: chebyshev.store_series(series, k, 0, xs[k], m, normalised != 0)                   <L 30>
    // adj: k = wp.tid()                                                                      <L 29>
    // adj: def _tables(xs: wp.array(dtype=wp.float64), m: int, normalised: int, series: wp.array3d(dtype=wp.float64)):  <L 28>
    return;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _tables_d35f7543_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__tables_d35f7543 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _tables_d35f7543_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _tables_d35f7543_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _tables_d35f7543_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__tables_d35f7543 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _tables_d35f7543_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _tables_d35f7543_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__tables_d35f7543 *_wp_args)
{
    _tables_d35f7543_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _tables_d35f7543_cpu_backward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__tables_d35f7543 *_wp_args,
    wp_args__tables_d35f7543 *_wp_adj_args)
{
    // Hoist both primal and adjoint descriptors out of the task loop.
    const auto bounds = *dim;
    auto args = *_wp_args;
    auto adj_args = *_wp_adj_args;
    if constexpr (wp_linear_contiguous)
    {
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _tables_d35f7543_cpu_kernel_backward<wp_linear_contiguous>(
                bounds, (size_t)task_index, &args, &adj_args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _tables_d35f7543_cpu_kernel_backward<wp_linear_contiguous>(
                bounds, task_index, &args, &adj_args);
        }
    }
}

static WP_FORCEINLINE void _tables_d35f7543_cpu_backward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__tables_d35f7543 *_wp_args,
    wp_args__tables_d35f7543 *_wp_adj_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _tables_d35f7543_cpu_backward_tasks<false>(dim, _wp_args, _wp_adj_args);
}

extern "C" {

WP_API void _tables_d35f7543_cpu_backward(
    wp::launch_bounds_t<1> *dim,
    wp_args__tables_d35f7543 *_wp_args,
    wp_args__tables_d35f7543 *_wp_adj_args)
{
    _tables_d35f7543_cpu_backward_dispatch(dim, _wp_args, _wp_adj_args);
}

} // extern C

