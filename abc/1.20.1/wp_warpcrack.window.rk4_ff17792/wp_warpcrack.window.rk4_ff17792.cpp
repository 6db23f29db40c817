#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 2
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


struct Lanes_d80eab3a
{
    wp::int32 lane;
    wp::int32 lanes;
    wp::int32 lane_row;
    wp::int32 row_lanes;
    wp::int32 lane_col;
    wp::int32 col_lanes;


    Lanes_d80eab3a() = default;
    CUDA_CALLABLE Lanes_d80eab3a(wp::int32 const& lane,
    wp::int32 const& lanes = {},
    wp::int32 const& lane_row = {},
    wp::int32 const& row_lanes = {},
    wp::int32 const& lane_col = {},
    wp::int32 const& col_lanes = {})
        : lane{lane}
        , lanes{lanes}
        , lane_row{lane_row}
        , row_lanes{row_lanes}
        , lane_col{lane_col}
        , col_lanes{col_lanes}

    {
    }

    CUDA_CALLABLE Lanes_d80eab3a& operator += (const Lanes_d80eab3a& rhs)
    {    lane += rhs.lane;
    lanes += rhs.lanes;
    lane_row += rhs.lane_row;
    row_lanes += rhs.row_lanes;
    lane_col += rhs.lane_col;
    col_lanes += rhs.col_lanes;

        return *this;}

};

static CUDA_CALLABLE void adj_Lanes_d80eab3a(wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 & adj_lane,
    wp::int32 & adj_lanes,
    wp::int32 & adj_lane_row,
    wp::int32 & adj_row_lanes,
    wp::int32 & adj_lane_col,
    wp::int32 & adj_col_lanes,
    Lanes_d80eab3a & adj_ret)
{
    adj_lane += adj_ret.lane;
    adj_lanes += adj_ret.lanes;
    adj_lane_row += adj_ret.lane_row;
    adj_row_lanes += adj_ret.row_lanes;
    adj_lane_col += adj_ret.lane_col;
    adj_col_lanes += adj_ret.col_lanes;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE Lanes_d80eab3a add(const Lanes_d80eab3a& a, const Lanes_d80eab3a& b)
{
    return Lanes_d80eab3a();
}

static CUDA_CALLABLE void adj_atomic_add(Lanes_d80eab3a* p, Lanes_d80eab3a t)
{
    wp::adj_atomic_add(&p->lane, t.lane);
    wp::adj_atomic_add(&p->lanes, t.lanes);
    wp::adj_atomic_add(&p->lane_row, t.lane_row);
    wp::adj_atomic_add(&p->row_lanes, t.row_lanes);
    wp::adj_atomic_add(&p->lane_col, t.lane_col);
    wp::adj_atomic_add(&p->col_lanes, t.col_lanes);
}




struct Window_c46d9f72
{
    wp::int32 r;
    wp::int32 lo;
    wp::int32 hi;
    wp::int32 first;
    wp::int32 last;
    wp::int32 offset;
    wp::int32 rows;
    wp::int32 sr;
    wp::int32 sk;
    wp::int32 sj;


    Window_c46d9f72() = default;
    CUDA_CALLABLE Window_c46d9f72(wp::int32 const& r,
    wp::int32 const& lo = {},
    wp::int32 const& hi = {},
    wp::int32 const& first = {},
    wp::int32 const& last = {},
    wp::int32 const& offset = {},
    wp::int32 const& rows = {},
    wp::int32 const& sr = {},
    wp::int32 const& sk = {},
    wp::int32 const& sj = {})
        : r{r}
        , lo{lo}
        , hi{hi}
        , first{first}
        , last{last}
        , offset{offset}
        , rows{rows}
        , sr{sr}
        , sk{sk}
        , sj{sj}

    {
    }

    CUDA_CALLABLE Window_c46d9f72& operator += (const Window_c46d9f72& rhs)
    {    r += rhs.r;
    lo += rhs.lo;
    hi += rhs.hi;
    first += rhs.first;
    last += rhs.last;
    offset += rhs.offset;
    rows += rhs.rows;
    sr += rhs.sr;
    sk += rhs.sk;
    sj += rhs.sj;

        return *this;}

};

static CUDA_CALLABLE void adj_Window_c46d9f72(wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 & adj_r,
    wp::int32 & adj_lo,
    wp::int32 & adj_hi,
    wp::int32 & adj_first,
    wp::int32 & adj_last,
    wp::int32 & adj_offset,
    wp::int32 & adj_rows,
    wp::int32 & adj_sr,
    wp::int32 & adj_sk,
    wp::int32 & adj_sj,
    Window_c46d9f72 & adj_ret)
{
    adj_r += adj_ret.r;
    adj_lo += adj_ret.lo;
    adj_hi += adj_ret.hi;
    adj_first += adj_ret.first;
    adj_last += adj_ret.last;
    adj_offset += adj_ret.offset;
    adj_rows += adj_ret.rows;
    adj_sr += adj_ret.sr;
    adj_sk += adj_ret.sk;
    adj_sj += adj_ret.sj;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE Window_c46d9f72 add(const Window_c46d9f72& a, const Window_c46d9f72& b)
{
    return Window_c46d9f72();
}

static CUDA_CALLABLE void adj_atomic_add(Window_c46d9f72* p, Window_c46d9f72 t)
{
    wp::adj_atomic_add(&p->r, t.r);
    wp::adj_atomic_add(&p->lo, t.lo);
    wp::adj_atomic_add(&p->hi, t.hi);
    wp::adj_atomic_add(&p->first, t.first);
    wp::adj_atomic_add(&p->last, t.last);
    wp::adj_atomic_add(&p->offset, t.offset);
    wp::adj_atomic_add(&p->rows, t.rows);
    wp::adj_atomic_add(&p->sr, t.sr);
    wp::adj_atomic_add(&p->sk, t.sk);
    wp::adj_atomic_add(&p->sj, t.sj);
}




struct Layout_fc006dd6
{
    wp::int32 section;
    wp::int32 sr;
    wp::int32 sk;
    wp::int32 sj;
    wp::int32 row_lanes;
    wp::int32 behind;
    wp::int32 ahead;


    Layout_fc006dd6() = default;
    CUDA_CALLABLE Layout_fc006dd6(wp::int32 const& section,
    wp::int32 const& sr = {},
    wp::int32 const& sk = {},
    wp::int32 const& sj = {},
    wp::int32 const& row_lanes = {},
    wp::int32 const& behind = {},
    wp::int32 const& ahead = {})
        : section{section}
        , sr{sr}
        , sk{sk}
        , sj{sj}
        , row_lanes{row_lanes}
        , behind{behind}
        , ahead{ahead}

    {
    }

    CUDA_CALLABLE Layout_fc006dd6& operator += (const Layout_fc006dd6& rhs)
    {    section += rhs.section;
    sr += rhs.sr;
    sk += rhs.sk;
    sj += rhs.sj;
    row_lanes += rhs.row_lanes;
    behind += rhs.behind;
    ahead += rhs.ahead;

        return *this;}

};

static CUDA_CALLABLE void adj_Layout_fc006dd6(wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 & adj_section,
    wp::int32 & adj_sr,
    wp::int32 & adj_sk,
    wp::int32 & adj_sj,
    wp::int32 & adj_row_lanes,
    wp::int32 & adj_behind,
    wp::int32 & adj_ahead,
    Layout_fc006dd6 & adj_ret)
{
    adj_section += adj_ret.section;
    adj_sr += adj_ret.sr;
    adj_sk += adj_ret.sk;
    adj_sj += adj_ret.sj;
    adj_row_lanes += adj_ret.row_lanes;
    adj_behind += adj_ret.behind;
    adj_ahead += adj_ret.ahead;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE Layout_fc006dd6 add(const Layout_fc006dd6& a, const Layout_fc006dd6& b)
{
    return Layout_fc006dd6();
}

static CUDA_CALLABLE void adj_atomic_add(Layout_fc006dd6* p, Layout_fc006dd6 t)
{
    wp::adj_atomic_add(&p->section, t.section);
    wp::adj_atomic_add(&p->sr, t.sr);
    wp::adj_atomic_add(&p->sk, t.sk);
    wp::adj_atomic_add(&p->sj, t.sj);
    wp::adj_atomic_add(&p->row_lanes, t.row_lanes);
    wp::adj_atomic_add(&p->behind, t.behind);
    wp::adj_atomic_add(&p->ahead, t.ahead);
}




struct EventLog_815d7147
{
    wp::array_t<wp::int32> count;
    wp::array_t<wp::int32> replica;
    wp::array_t<wp::int32> row;
    wp::array_t<wp::int32> column;
    wp::array_t<wp::int32> kind;
    wp::array_t<wp::int32> span;
    wp::array_t<wp::float64> time;


    EventLog_815d7147() = default;
    CUDA_CALLABLE EventLog_815d7147(wp::array_t<wp::int32> const& count,
    wp::array_t<wp::int32> const& replica = {},
    wp::array_t<wp::int32> const& row = {},
    wp::array_t<wp::int32> const& column = {},
    wp::array_t<wp::int32> const& kind = {},
    wp::array_t<wp::int32> const& span = {},
    wp::array_t<wp::float64> const& time = {})
        : count{count}
        , replica{replica}
        , row{row}
        , column{column}
        , kind{kind}
        , span{span}
        , time{time}

    {
    }

    CUDA_CALLABLE EventLog_815d7147& operator += (const EventLog_815d7147& rhs)
    {
        return *this;}

};

static CUDA_CALLABLE void adj_EventLog_815d7147(wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::float64> const&,
    wp::array_t<wp::int32> & adj_count,
    wp::array_t<wp::int32> & adj_replica,
    wp::array_t<wp::int32> & adj_row,
    wp::array_t<wp::int32> & adj_column,
    wp::array_t<wp::int32> & adj_kind,
    wp::array_t<wp::int32> & adj_span,
    wp::array_t<wp::float64> & adj_time,
    EventLog_815d7147 & adj_ret)
{
    adj_count = adj_ret.count;
    adj_replica = adj_ret.replica;
    adj_row = adj_ret.row;
    adj_column = adj_ret.column;
    adj_kind = adj_ret.kind;
    adj_span = adj_ret.span;
    adj_time = adj_ret.time;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE EventLog_815d7147 add(const EventLog_815d7147& a, const EventLog_815d7147& b)
{
    return EventLog_815d7147();
}

static CUDA_CALLABLE void adj_atomic_add(EventLog_815d7147* p, EventLog_815d7147 t)
{
    wp::adj_atomic_add(&p->count, t.count);
    wp::adj_atomic_add(&p->replica, t.replica);
    wp::adj_atomic_add(&p->row, t.row);
    wp::adj_atomic_add(&p->column, t.column);
    wp::adj_atomic_add(&p->kind, t.kind);
    wp::adj_atomic_add(&p->span, t.span);
    wp::adj_atomic_add(&p->time, t.time);
}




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




struct DeviceBreakRule_568f7c6a
{
    wp::int32 breakable_row;
    wp::float32 strain_critical;
    wp::float32 strain_tolerance;
    wp::float32 inv_spacing;
    wp::float32 displacement_bound;
    wp::int32 crack_row;
    wp::int32 stop_column;
    wp::int32 reach;


    DeviceBreakRule_568f7c6a() = default;
    CUDA_CALLABLE DeviceBreakRule_568f7c6a(wp::int32 const& breakable_row,
    wp::float32 const& strain_critical = {},
    wp::float32 const& strain_tolerance = {},
    wp::float32 const& inv_spacing = {},
    wp::float32 const& displacement_bound = {},
    wp::int32 const& crack_row = {},
    wp::int32 const& stop_column = {},
    wp::int32 const& reach = {})
        : breakable_row{breakable_row}
        , strain_critical{strain_critical}
        , strain_tolerance{strain_tolerance}
        , inv_spacing{inv_spacing}
        , displacement_bound{displacement_bound}
        , crack_row{crack_row}
        , stop_column{stop_column}
        , reach{reach}

    {
    }

    CUDA_CALLABLE DeviceBreakRule_568f7c6a& operator += (const DeviceBreakRule_568f7c6a& rhs)
    {    breakable_row += rhs.breakable_row;
    strain_critical += rhs.strain_critical;
    strain_tolerance += rhs.strain_tolerance;
    inv_spacing += rhs.inv_spacing;
    displacement_bound += rhs.displacement_bound;
    crack_row += rhs.crack_row;
    stop_column += rhs.stop_column;
    reach += rhs.reach;

        return *this;}

};

static CUDA_CALLABLE void adj_DeviceBreakRule_568f7c6a(wp::int32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 & adj_breakable_row,
    wp::float32 & adj_strain_critical,
    wp::float32 & adj_strain_tolerance,
    wp::float32 & adj_inv_spacing,
    wp::float32 & adj_displacement_bound,
    wp::int32 & adj_crack_row,
    wp::int32 & adj_stop_column,
    wp::int32 & adj_reach,
    DeviceBreakRule_568f7c6a & adj_ret)
{
    adj_breakable_row += adj_ret.breakable_row;
    adj_strain_critical += adj_ret.strain_critical;
    adj_strain_tolerance += adj_ret.strain_tolerance;
    adj_inv_spacing += adj_ret.inv_spacing;
    adj_displacement_bound += adj_ret.displacement_bound;
    adj_crack_row += adj_ret.crack_row;
    adj_stop_column += adj_ret.stop_column;
    adj_reach += adj_ret.reach;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE DeviceBreakRule_568f7c6a add(const DeviceBreakRule_568f7c6a& a, const DeviceBreakRule_568f7c6a& b)
{
    return DeviceBreakRule_568f7c6a();
}

static CUDA_CALLABLE void adj_atomic_add(DeviceBreakRule_568f7c6a* p, DeviceBreakRule_568f7c6a t)
{
    wp::adj_atomic_add(&p->breakable_row, t.breakable_row);
    wp::adj_atomic_add(&p->strain_critical, t.strain_critical);
    wp::adj_atomic_add(&p->strain_tolerance, t.strain_tolerance);
    wp::adj_atomic_add(&p->inv_spacing, t.inv_spacing);
    wp::adj_atomic_add(&p->displacement_bound, t.displacement_bound);
    wp::adj_atomic_add(&p->crack_row, t.crack_row);
    wp::adj_atomic_add(&p->stop_column, t.stop_column);
    wp::adj_atomic_add(&p->reach, t.reach);
}




struct WindowBuffers_c86d0f8b
{
    wp::array_t<wp::float32> scratch;
    wp::array_t<wp::uint8> window_bonds;
    wp::array_t<wp::float32> votes;


    WindowBuffers_c86d0f8b() = default;
    CUDA_CALLABLE WindowBuffers_c86d0f8b(wp::array_t<wp::float32> const& scratch,
    wp::array_t<wp::uint8> const& window_bonds = {},
    wp::array_t<wp::float32> const& votes = {})
        : scratch{scratch}
        , window_bonds{window_bonds}
        , votes{votes}

    {
    }

    CUDA_CALLABLE WindowBuffers_c86d0f8b& operator += (const WindowBuffers_c86d0f8b& rhs)
    {
        return *this;}

};

static CUDA_CALLABLE void adj_WindowBuffers_c86d0f8b(wp::array_t<wp::float32> const&,
    wp::array_t<wp::uint8> const&,
    wp::array_t<wp::float32> const&,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::uint8> & adj_window_bonds,
    wp::array_t<wp::float32> & adj_votes,
    WindowBuffers_c86d0f8b & adj_ret)
{
    adj_scratch = adj_ret.scratch;
    adj_window_bonds = adj_ret.window_bonds;
    adj_votes = adj_ret.votes;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE WindowBuffers_c86d0f8b add(const WindowBuffers_c86d0f8b& a, const WindowBuffers_c86d0f8b& b)
{
    return WindowBuffers_c86d0f8b();
}

static CUDA_CALLABLE void adj_atomic_add(WindowBuffers_c86d0f8b* p, WindowBuffers_c86d0f8b t)
{
    wp::adj_atomic_add(&p->scratch, t.scratch);
    wp::adj_atomic_add(&p->window_bonds, t.window_bonds);
    wp::adj_atomic_add(&p->votes, t.votes);
}




// /work/main/warpcrack/window/layout.py:68
static Lanes_d80eab3a lanes_of_0(
    wp::int32 var_lane,
    wp::int32 var_lanes,
    wp::int32 var_row_lanes)
{
    //---------
    // primal vars
    Lanes_d80eab3a var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    //---------
    // forward
    // def lanes_of(lane: int, lanes: int, row_lanes: int) -> Lanes:                          <L 69>
    // out = Lanes()                                                                          <L 70>
    var_0 = Lanes_d80eab3a();
    // out.lane = lane                                                                        <L 71>
    var_0.lane = var_lane;
    // out.lanes = lanes                                                                      <L 72>
    var_0.lanes = var_lanes;
    // out.lane_row = lane % row_lanes                                                        <L 73>
    var_1 = wp::mod(var_lane, var_row_lanes);
    var_0.lane_row = var_1;
    // out.row_lanes = row_lanes                                                              <L 74>
    var_0.row_lanes = var_row_lanes;
    // out.lane_col = lane / row_lanes                                                        <L 75>
    var_2 = wp::div(var_lane, var_row_lanes);
    var_0.lane_col = var_2;
    // out.col_lanes = lanes / row_lanes                                                      <L 76>
    var_3 = wp::div(var_lanes, var_row_lanes);
    var_0.col_lanes = var_3;
    // return out                                                                             <L 77>
    return var_0;
}


// /work/main/warpcrack/window/layout.py:139
static void clear_votes_0(
    wp::array_t<wp::float32> var_votes,
    wp::int32 var_slot,
    wp::int32 var_r)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 2.0;
    wp::float32 var_1;
    const wp::int32 var_2 = 0;
    const wp::float32 var_3 = 0.0;
    wp::float32 var_4;
    const wp::int32 var_5 = 1;
    const wp::float32 var_6 = 0.0;
    wp::float32 var_7;
    const wp::int32 var_8 = 2;
    const wp::float32 var_9 = 0.0;
    wp::float32 var_10;
    const wp::int32 var_11 = 3;
    //---------
    // forward
    // def clear_votes(votes: wp.array3d(dtype=wp.float32), slot: int, r: int):               <L 140>
    // votes[slot, r, VOTE_CROSSING] = wp.float32(2.0)                                        <L 141>
    var_1 = wp::float32(var_0);
    wp::array_store(var_votes, var_slot, var_r, var_2, var_1);
    // votes[slot, r, VOTE_AT_CRITICAL] = wp.float32(0.0)                                     <L 142>
    var_4 = wp::float32(var_3);
    wp::array_store(var_votes, var_slot, var_r, var_5, var_4);
    // votes[slot, r, VOTE_UNSTABLE] = wp.float32(0.0)                                        <L 143>
    var_7 = wp::float32(var_6);
    wp::array_store(var_votes, var_slot, var_r, var_8, var_7);
    // votes[slot, r, VOTE_ENDED] = wp.float32(0.0)                                           <L 144>
    var_10 = wp::float32(var_9);
    wp::array_store(var_votes, var_slot, var_r, var_11, var_10);
}


// /work/main/warpcrack/window/layout.py:98
static Window_c46d9f72 window_at_0(
    Layout_fc006dd6 var_layout,
    wp::int32 var_r,
    wp::int32 var_tip,
    wp::int32 var_rows,
    wp::int32 var_cols)
{
    //---------
    // primal vars
    Window_c46d9f72 var_0;
    wp::int32* var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 0;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    wp::int32 var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    wp::int32 var_11;
    wp::int32* var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 0;
    wp::int32 var_17;
    wp::int32* var_18;
    const wp::int32 var_19 = 1;
    wp::int32 var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    wp::int32 var_24;
    wp::int32* var_25;
    wp::int32 var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::int32* var_30;
    wp::int32 var_31;
    wp::int32 var_32;
    wp::int32* var_33;
    wp::int32 var_34;
    wp::int32 var_35;
    wp::int32* var_36;
    wp::int32 var_37;
    wp::int32 var_38;
    //---------
    // forward
    // def window_at(layout: Layout, r: int, tip: int, rows: int, cols: int) -> Window:       <L 99>
    // w = Window()                                                                           <L 101>
    var_0 = Window_c46d9f72();
    // w.r = r                                                                                <L 102>
    var_0.r = var_r;
    // w.lo = wp.max(tip - layout.behind, 0)                                                  <L 103>
    var_1 = &((var_layout).behind);
    var_3 = wp::load(var_1);
    var_2 = wp::sub(var_tip, var_3);
    var_5 = wp::max(var_2, var_4);
    var_0.lo = var_5;
    // w.hi = wp.min(tip + layout.ahead, cols - 1)                                            <L 104>
    var_6 = &((var_layout).ahead);
    var_8 = wp::load(var_6);
    var_7 = wp::add(var_tip, var_8);
    var_10 = wp::sub(var_cols, var_9);
    var_11 = wp::min(var_7, var_10);
    var_0.hi = var_11;
    // w.first = wp.max(w.lo - 1, 0)                                                          <L 105>
    var_12 = &((var_0).lo);
    var_15 = wp::load(var_12);
    var_14 = wp::sub(var_15, var_13);
    var_17 = wp::max(var_14, var_16);
    var_0.first = var_17;
    // w.last = wp.min(w.hi + 1, cols - 1)                                                    <L 106>
    var_18 = &((var_0).hi);
    var_21 = wp::load(var_18);
    var_20 = wp::add(var_21, var_19);
    var_23 = wp::sub(var_cols, var_22);
    var_24 = wp::min(var_20, var_23);
    var_0.last = var_24;
    // w.offset = tip - layout.behind - 1                                                     <L 107>
    var_25 = &((var_layout).behind);
    var_27 = wp::load(var_25);
    var_26 = wp::sub(var_tip, var_27);
    var_29 = wp::sub(var_26, var_28);
    var_0.offset = var_29;
    // w.rows = rows                                                                          <L 108>
    var_0.rows = var_rows;
    // w.sr = layout.sr                                                                       <L 109>
    var_30 = &((var_layout).sr);
    var_32 = wp::load(var_30);
    var_31 = wp::copy(var_32);
    var_0.sr = var_31;
    // w.sk = layout.sk                                                                       <L 110>
    var_33 = &((var_layout).sk);
    var_35 = wp::load(var_33);
    var_34 = wp::copy(var_35);
    var_0.sk = var_34;
    // w.sj = layout.sj                                                                       <L 111>
    var_36 = &((var_layout).sj);
    var_38 = wp::load(var_36);
    var_37 = wp::copy(var_38);
    var_0.sj = var_37;
    // return w                                                                               <L 112>
    return var_0;
}


// /work/main/warpcrack/breaking.py:131
static void record_event_0(
    wp::int32 var_r,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::int32 var_kind,
    wp::int32 var_span,
    wp::float64 var_t,
    EventLog_815d7147 var_events)
{
    //---------
    // primal vars
    wp::array_t<wp::int32>* var_0;
    const wp::int32 var_1 = 0;
    const wp::int32 var_2 = 1;
    wp::int32 var_3;
    wp::array_t<wp::int32> var_4;
    wp::array_t<wp::float64>* var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 0;
    wp::int32 var_8;
    wp::shape_t var_9;
    bool var_10;
    wp::array_t<wp::int32>* var_11;
    wp::array_t<wp::int32> var_12;
    wp::array_t<wp::int32>* var_13;
    wp::array_t<wp::int32> var_14;
    wp::array_t<wp::int32>* var_15;
    wp::array_t<wp::int32> var_16;
    wp::array_t<wp::int32>* var_17;
    wp::array_t<wp::int32> var_18;
    wp::array_t<wp::int32>* var_19;
    wp::array_t<wp::int32> var_20;
    wp::array_t<wp::float64>* var_21;
    wp::array_t<wp::float64> var_22;
    //---------
    // forward
    // def record_event(                                                                      <L 132>
    // k = wp.atomic_add(events.count, 0, 1)                                                  <L 142>
    var_0 = &((var_events).count);
    var_4 = wp::load(var_0);
    var_3 = wp::atomic_add(var_4, var_1, var_2);
    // if k < events.time.shape[0]:                                                           <L 143>
    var_5 = &((var_events).time);
    var_6 = &(var_5->shape);
    var_9 = wp::load(var_6);
    var_8 = wp::extract(var_9, var_7);
    var_10 = (var_3 < var_8);
    if (var_10) {
        // events.replica[k] = r                                                              <L 144>
        var_11 = &((var_events).replica);
        var_12 = wp::load(var_11);
        wp::array_store(var_12, var_3, var_r);
        // events.row[k] = j                                                                  <L 145>
        var_13 = &((var_events).row);
        var_14 = wp::load(var_13);
        wp::array_store(var_14, var_3, var_j);
        // events.column[k] = i                                                               <L 146>
        var_15 = &((var_events).column);
        var_16 = wp::load(var_15);
        wp::array_store(var_16, var_3, var_i);
        // events.kind[k] = kind                                                              <L 147>
        var_17 = &((var_events).kind);
        var_18 = wp::load(var_17);
        wp::array_store(var_18, var_3, var_kind);
        // events.span[k] = span                                                              <L 148>
        var_19 = &((var_events).span);
        var_20 = wp::load(var_19);
        wp::array_store(var_20, var_3, var_span);
        // events.time[k] = t                                                                 <L 149>
        var_21 = &((var_events).time);
        var_22 = wp::load(var_21);
        wp::array_store(var_22, var_3, var_t);
    }
}


// /work/main/warpcrack/window/wake.py:219
static wp::int32 tear_flaps_0(
    wp::array_t<wp::uint8> var_bonds,
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::float64 var_t,
    wp::float64 var_slack,
    EventLog_815d7147 var_events)
{
    //---------
    // primal vars
    wp::shape_t* var_0;
    const wp::int32 var_1 = 2;
    wp::int32 var_2;
    wp::shape_t var_3;
    const wp::int32 var_4 = 0;
    wp::int32 var_5;
    const wp::int32 var_6 = -1;
    wp::int32 var_7;
    const wp::int32 var_8 = -1;
    wp::int32 var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::range_t var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = -1;
    wp::int32 var_15;
    bool var_16;
    wp::array_t<wp::float64>* var_17;
    wp::array_t<wp::float64> var_18;
    wp::float64* var_19;
    wp::float64 var_20;
    bool var_21;
    const wp::int32 var_22 = 2;
    wp::float64 var_23;
    wp::array_t<wp::int32>* var_24;
    wp::array_t<wp::int32> var_25;
    wp::int32* var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 2;
    wp::int32 var_29;
    wp::uint8* var_30;
    const wp::uint8 var_31 = 254;
    wp::uint8 var_32;
    const wp::int32 var_33 = 3;
    wp::uint8 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    wp::int32 var_37;
    wp::int32 var_38;
    wp::int32 var_39;
    wp::int32 var_40;
    bool var_41;
    const wp::int32 var_42 = 0;
    bool var_43;
    bool var_44;
    bool var_45;
    bool var_46;
    const wp::int32 var_47 = 0;
    wp::int32 var_48;
    const wp::int32 var_49 = -1;
    wp::int32 var_50;
    bool var_51;
    const wp::int32 var_52 = 0;
    bool var_53;
    const wp::int32 var_54 = 0;
    bool var_55;
    wp::int32 var_56;
    wp::int32 var_57;
    wp::int32 var_58;
    wp::int32 var_59;
    //---------
    // forward
    // def tear_flaps(bonds: wp.array3d(dtype=wp.uint8), wake: Wake, r: int, t: wp.float64, slack: wp.float64,       <L 220>
    // cols = bonds.shape[2]                                                                  <L 227>
    var_0 = &(var_bonds.shape);
    var_3 = wp::load(var_0);
    var_2 = wp::extract(var_3, var_1);
    // torn = int(0)                                                                          <L 228>
    var_5 = wp::int(var_4);
    // start = int(-1)                                                                        <L 229>
    var_7 = wp::int(var_6);
    // start_row = int(-1)                                                                    <L 230>
    var_9 = wp::int(var_8);
    // for i in range(cols + 1):                                                              <L 231>
    var_11 = wp::add(var_2, var_10);
    var_12 = wp::range(var_11);
    start_for_0:;
        if (iter_cmp(var_12) == 0) goto end_for_0;
        var_13 = wp::iter_next(var_12);
        // row = int(-1)                                                                      <L 232>
        var_15 = wp::int(var_14);
        // if i < cols:                                                                       <L 233>
        var_16 = (var_13 < var_2);
        if (var_16) {
            // if wake.break_time[r, i] <= t + slack:                                         <L 234>
            var_17 = &((var_wake).break_time);
            var_18 = wp::load(var_17);
            var_19 = wp::address(var_18, var_r, var_13);
            var_20 = wp::add(var_t, var_slack);
            var_23 = wp::load(var_19, var_18, var_22);
            var_21 = (var_23 <= var_20);
            if (var_21) {
                // row = wake.break_row[r, i]                                                 <L 235>
                var_24 = &((var_wake).break_row);
                var_25 = wp::load(var_24);
                var_26 = wp::address(var_25, var_r, var_13);
                var_29 = wp::load(var_26, var_25, var_28);
                var_27 = wp::copy(var_29);
                // bonds[r, row, i] = bonds[r, row, i] & KEEP_ALL_BUT_UP                      <L 236>
                var_30 = wp::address(var_bonds, var_r, var_27, var_13);
                var_34 = wp::load(var_30, var_bonds, var_33);
                var_32 = wp::bit_and(var_34, var_31);
                wp::array_store(var_bonds, var_r, var_27, var_13, var_32);
                // torn += 1                                                                  <L 237>
                var_36 = wp::add(var_5, var_35);
            }
            var_37 = wp::where(var_21, var_36, var_5);
            var_38 = wp::where(var_21, var_27, var_15);
        }
        var_39 = wp::where(var_16, var_37, var_5);
        var_40 = wp::where(var_16, var_38, var_15);
        // if start >= 0 and (row != start_row or i == cols):                                 <L 238>
        var_43 = (var_7 >= var_42);
        var_41 = var_43;
        if (var_41) {
            var_45 = (var_40 != var_9);
            var_44 = var_45;
            if (!var_44) {
                var_46 = (var_13 == var_2);
                var_44 = var_44 || var_46;
            }
            var_41 = var_41 && var_44;
        }
        if (var_41) {
            // record_event(r, start_row, start, 0, i - start, t, events)                     <L 239>
            var_48 = wp::sub(var_13, var_7);
            record_event_0(var_r, var_9, var_7, var_47, var_48, var_t, var_events);
            // start = -1                                                                     <L 240>
        }
        var_50 = wp::where(var_41, var_49, var_7);
        // if row >= 0 and start < 0:                                                         <L 241>
        var_53 = (var_40 >= var_52);
        var_51 = var_53;
        if (var_51) {
            var_55 = (var_50 < var_54);
            var_51 = var_51 && var_55;
        }
        if (var_51) {
            // start = i                                                                      <L 242>
            var_56 = wp::copy(var_13);
            // start_row = row                                                                <L 243>
            var_57 = wp::copy(var_40);
        }
        var_58 = wp::where(var_51, var_56, var_50);
        var_59 = wp::where(var_51, var_57, var_9);
        wp::assign(var_5, var_39);
        wp::assign(var_7, var_58);
        wp::assign(var_9, var_59);
        goto start_for_0;
    end_for_0:;
    // return torn                                                                            <L 244>
    return var_5;
}


// /work/main/warpcrack/window/moves.py:115
static void finish_replica_0(
    wp::array_t<wp::uint8> var_bonds,
    Wake_763ebda9 var_wake,
    wp::array_t<wp::int32> var_stop_reason,
    wp::int32 var_r,
    wp::float64 var_t,
    wp::float64 var_min_step,
    EventLog_815d7147 var_events)
{
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    bool var_2;
    wp::int32* var_3;
    const wp::int32 var_4 = 4;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    //---------
    // forward
    // def finish_replica(bonds: wp.array3d(dtype=wp.uint8), wake: Wake, stop_reason: wp.array(dtype=wp.int32), r: int,       <L 116>
    // if tear_flaps(bonds, wake, r, t, min_step, events) > 0:                                <L 119>
    var_0 = tear_flaps_0(var_bonds, var_wake, var_r, var_t, var_min_step, var_events);
    var_2 = (var_0 > var_1);
    if (var_2) {
        // stop_reason[r] = wp.max(stop_reason[r], STOP_BULK_FAILURE)                         <L 120>
        var_3 = wp::address(var_stop_reason, var_r);
        var_7 = wp::load(var_3, var_stop_reason, var_6);
        var_5 = wp::max(var_7, var_4);
        wp::array_store(var_stop_reason, var_r, var_5);
    }
}


// /work/main/warpcrack/window/layout.py:115
static wp::int32 column_start_0(
    Window_c46d9f72 var_w,
    wp::int32 var_i)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32* var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::int32 var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    wp::int32* var_8;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::int32 var_11;
    //---------
    // forward
    // def column_start(w: Window, i: int) -> int:                                            <L 116>
    // return w.r * w.sr + (i - w.offset) * w.sk                                              <L 118>
    var_0 = &((var_w).r);
    var_1 = &((var_w).sr);
    var_3 = wp::load(var_0);
    var_4 = wp::load(var_1);
    var_2 = wp::mul(var_3, var_4);
    var_5 = &((var_w).offset);
    var_7 = wp::load(var_5);
    var_6 = wp::sub(var_i, var_7);
    var_8 = &((var_w).sk);
    var_10 = wp::load(var_8);
    var_9 = wp::mul(var_6, var_10);
    var_11 = wp::add(var_2, var_9);
    return var_11;
}


// /work/main/warpcrack/window/layout.py:121
static void store_window_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32* var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::int32 var_4;
    wp::int32* var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::int32 var_8;
    wp::int32* var_9;
    wp::range_t var_10;
    wp::int32 var_11;
    wp::int32 var_12;
    wp::int32 var_13;
    wp::int32* var_14;
    wp::int32* var_15;
    wp::int32* var_16;
    wp::range_t var_17;
    wp::int32 var_18;
    wp::int32 var_19;
    wp::int32 var_20;
    wp::int32 var_21;
    wp::int32 var_22;
    wp::int32* var_23;
    wp::int32 var_24;
    wp::int32 var_25;
    wp::int32 var_26;
    wp::float32* var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 1;
    wp::float32 var_30;
    const wp::int32 var_31 = 0;
    wp::int32* var_32;
    wp::int32 var_33;
    //---------
    // forward
    // def store_window(state: wp.array4d(dtype=wp.float32), scratch: wp.array(dtype=wp.float32), base: int, w: Window,       <L 122>
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 125>
    var_0 = &((var_w).first);
    var_1 = &((var_lanes).lane_col);
    var_3 = wp::load(var_0);
    var_4 = wp::load(var_1);
    var_2 = wp::add(var_3, var_4);
    var_5 = &((var_w).last);
    var_8 = wp::load(var_5);
    var_7 = wp::add(var_8, var_6);
    var_9 = &((var_lanes).col_lanes);
    var_11 = wp::load(var_9);
    var_10 = wp::range(var_2, var_7, var_11);
    start_for_0:;
        if (iter_cmp(var_10) == 0) goto end_for_0;
        var_12 = wp::iter_next(var_10);
        // cb = column_start(w, i)                                                            <L 126>
        var_13 = column_start_0(var_w, var_12);
        // for j in range(lanes.lane_row, w.rows, lanes.row_lanes):                           <L 127>
        var_14 = &((var_lanes).lane_row);
        var_15 = &((var_w).rows);
        var_16 = &((var_lanes).row_lanes);
        var_18 = wp::load(var_14);
        var_19 = wp::load(var_15);
        var_20 = wp::load(var_16);
        var_17 = wp::range(var_18, var_19, var_20);
        start_for_2:;
            if (iter_cmp(var_17) == 0) goto end_for_2;
            var_21 = wp::iter_next(var_17);
            // state[0, w.r, j, i] = scratch[base + cb + j * w.sj]                            <L 128>
            var_22 = wp::add(var_base, var_13);
            var_23 = &((var_w).sj);
            var_25 = wp::load(var_23);
            var_24 = wp::mul(var_21, var_25);
            var_26 = wp::add(var_22, var_24);
            var_27 = wp::address(var_scratch, var_26);
            var_30 = wp::load(var_27, var_scratch, var_29);
            var_28 = wp::copy(var_30);
            var_32 = &((var_w).r);
            var_33 = wp::load(var_32);
            wp::array_store(var_state, var_31, var_33, var_21, var_12, var_28);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
}


// /work/main/warpcrack/window/moves.py:141
static void leave_launch_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float32> var_scratch,
    Wake_763ebda9 var_wake,
    wp::array_t<wp::int32> var_stop_reason,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    bool var_entered,
    bool var_running,
    wp::int32 var_loaded,
    wp::float64 var_t,
    wp::float64 var_min_step,
    EventLog_815d7147 var_events)
{
    //---------
    // primal vars
    bool var_0;
    wp::int32* var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    wp::int32 var_4;
    bool var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 0;
    bool var_9;
    //---------
    // forward
    // def leave_launch(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8),       <L 142>
    // if lanes.lane == 0 and entered and not running:                                        <L 148>
    var_1 = &((var_lanes).lane);
    var_4 = wp::load(var_1);
    var_3 = (var_4 == var_2);
    var_0 = var_3;
    if (var_0) {
        var_0 = var_0 && var_entered;
    }
    if (var_0) {
        var_5 = wp::unot(var_running);
        var_0 = var_0 && var_5;
    }
    if (var_0) {
        // finish_replica(bonds, wake, stop_reason, w.r, t, min_step, events)                 <L 149>
        var_6 = &((var_w).r);
        var_7 = wp::load(var_6);
        finish_replica_0(var_bonds, var_wake, var_stop_reason, var_7, var_t, var_min_step, var_events);
    }
    // if loaded == 0:                                                                        <L 150>
    var_9 = (var_loaded == var_8);
    if (var_9) {
        // store_window(state, scratch, base, w, lanes)                                       <L 151>
        store_window_0(var_state, var_scratch, var_base, var_w, var_lanes);
    }
}


// /work/main/warpcrack/window/layout.py:147
static void load_window_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32* var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::int32 var_4;
    wp::int32* var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::int32 var_8;
    wp::int32* var_9;
    wp::range_t var_10;
    wp::int32 var_11;
    wp::int32 var_12;
    wp::int32 var_13;
    wp::int32* var_14;
    wp::int32* var_15;
    wp::int32* var_16;
    wp::range_t var_17;
    wp::int32 var_18;
    wp::int32 var_19;
    wp::int32 var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 0;
    wp::int32* var_23;
    wp::int32 var_24;
    wp::float32* var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 4;
    wp::float32 var_28;
    wp::int32 var_29;
    wp::int32* var_30;
    wp::int32 var_31;
    wp::int32 var_32;
    wp::int32 var_33;
    wp::int32* var_34;
    wp::int32 var_35;
    wp::uint8* var_36;
    wp::uint8 var_37;
    const wp::int32 var_38 = 3;
    wp::uint8 var_39;
    wp::int32* var_40;
    wp::int32 var_41;
    wp::int32 var_42;
    wp::int32 var_43;
    //---------
    // forward
    // def load_window(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8),       <L 148>
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 152>
    var_0 = &((var_w).first);
    var_1 = &((var_lanes).lane_col);
    var_3 = wp::load(var_0);
    var_4 = wp::load(var_1);
    var_2 = wp::add(var_3, var_4);
    var_5 = &((var_w).last);
    var_8 = wp::load(var_5);
    var_7 = wp::add(var_8, var_6);
    var_9 = &((var_lanes).col_lanes);
    var_11 = wp::load(var_9);
    var_10 = wp::range(var_2, var_7, var_11);
    start_for_0:;
        if (iter_cmp(var_10) == 0) goto end_for_0;
        var_12 = wp::iter_next(var_10);
        // cb = column_start(w, i)                                                            <L 153>
        var_13 = column_start_0(var_w, var_12);
        // for j in range(lanes.lane_row, w.rows, lanes.row_lanes):                           <L 154>
        var_14 = &((var_lanes).lane_row);
        var_15 = &((var_w).rows);
        var_16 = &((var_lanes).row_lanes);
        var_18 = wp::load(var_14);
        var_19 = wp::load(var_15);
        var_20 = wp::load(var_16);
        var_17 = wp::range(var_18, var_19, var_20);
        start_for_2:;
            if (iter_cmp(var_17) == 0) goto end_for_2;
            var_21 = wp::iter_next(var_17);
            // scratch[base + cb + j * w.sj] = state[0, w.r, j, i]                            <L 155>
            var_23 = &((var_w).r);
            var_24 = wp::load(var_23);
            var_25 = wp::address(var_state, var_22, var_24, var_21, var_12);
            var_28 = wp::load(var_25, var_state, var_27);
            var_26 = wp::copy(var_28);
            var_29 = wp::add(var_base, var_13);
            var_30 = &((var_w).sj);
            var_32 = wp::load(var_30);
            var_31 = wp::mul(var_21, var_32);
            var_33 = wp::add(var_29, var_31);
            wp::array_store(var_scratch, var_33, var_26);
            // window_bonds[cb + j * w.sj] = bonds[w.r, j, i]                                 <L 156>
            var_34 = &((var_w).r);
            var_35 = wp::load(var_34);
            var_36 = wp::address(var_bonds, var_35, var_21, var_12);
            var_39 = wp::load(var_36, var_bonds, var_38);
            var_37 = wp::copy(var_39);
            var_40 = &((var_w).sj);
            var_42 = wp::load(var_40);
            var_41 = wp::mul(var_21, var_42);
            var_43 = wp::add(var_13, var_41);
            wp::array_store(var_window_bonds, var_43, var_37);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
}


// /work/main/warpcrack/window/layout.py:18
static CUDA_CALLABLE void block_barrier_0(
    )
{
WP_TILE_SYNC();}


// /work/main/warpcrack/kernels.py:33
static wp::float64 clamp_step_0(
    wp::float64 var_h,
    wp::float64 var_t,
    wp::float64 var_until,
    wp::float64 var_min_step)
{
    //---------
    // primal vars
    wp::float64 var_0;
    bool var_1;
    bool var_2;
    bool var_3;
    //---------
    // forward
    // def clamp_step(h: wp.float64, t: wp.float64, until: wp.float64, min_step: wp.float64) -> wp.float64:       <L 34>
    // remaining = until - t                                                                  <L 36>
    var_0 = wp::sub(var_until, var_t);
    // if remaining > min_step and remaining < h:                                             <L 37>
    var_2 = (var_0 > var_min_step);
    var_1 = var_2;
    if (var_1) {
        var_3 = (var_0 < var_h);
        var_1 = var_1 && var_3;
    }
    if (var_1) {
        // return remaining                                                                   <L 38>
        return var_0;
    }
    // return h                                                                               <L 39>
    return var_h;
}


// /work/main/warpcrack/kernels.py:358
static wp::float64 capped_step_0(
    wp::float64 var_h,
    wp::float64 var_t,
    wp::float64 var_last_advance,
    wp::float64 var_interval,
    wp::float64 var_steps_per_advance,
    wp::float64 var_shortest_step)
{
    //---------
    // primal vars
    wp::float64 var_0;
    bool var_1;
    wp::float64 var_2;
    wp::float64 var_3;
    wp::float64 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    //---------
    // forward
    // def capped_step(h: wp.float64, t: wp.float64, last_advance: wp.float64, interval: wp.float64,       <L 359>
    // if steps_per_advance <= wp.float64(0.0):                                               <L 362>
    var_0 = 0.0;
    var_1 = (var_steps_per_advance <= var_0);
    if (var_1) {
        // return h                                                                           <L 363>
        return var_h;
    }
    // expected = wp.max(interval, t - last_advance)                                          <L 364>
    var_2 = wp::sub(var_t, var_last_advance);
    var_3 = wp::max(var_interval, var_2);
    // return wp.min(h, wp.max(expected / steps_per_advance, shortest_step))                  <L 365>
    var_4 = wp::div(var_3, var_steps_per_advance);
    var_5 = wp::max(var_4, var_shortest_step);
    var_6 = wp::min(var_h, var_5);
    return var_6;
}


// /work/main/warpcrack/kernels.py:28
static wp::float32 top_displacement_0(
    wp::float64 var_top_offset,
    wp::float64 var_top_speed,
    wp::float64 var_t)
{
    //---------
    // primal vars
    wp::float64 var_0;
    wp::float64 var_1;
    wp::float32 var_2;
    //---------
    // forward
    // def top_displacement(top_offset: wp.float64, top_speed: wp.float64, t: wp.float64) -> wp.float32:       <L 29>
    // return wp.float32(top_offset + top_speed * t)                                          <L 30>
    var_0 = wp::mul(var_top_speed, var_t);
    var_1 = wp::add(var_top_offset, var_0);
    var_2 = wp::float32(var_1);
    return var_2;
}


// /work/main/warpcrack/breaking.py:103
static wp::float32 spring_pull_0(
    wp::float32 var_pull,
    bool var_intact,
    wp::float32 var_u_other,
    wp::float32 var_u_here)
{
    //---------
    // primal vars
    bool var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    //---------
    // forward
    // def spring_pull(pull: wp.float32, intact: bool, u_other: wp.float32, u_here: wp.float32) -> wp.float32:       <L 104>
    // if intact:                                                                             <L 108>
    var_0 = wp::copy(var_intact);
    if (var_0) {
        // return pull + (u_other - u_here)                                                   <L 109>
        var_1 = wp::sub(var_u_other, var_u_here);
        var_2 = wp::add(var_pull, var_1);
        return var_2;
    }
    // return pull                                                                            <L 110>
    return var_pull;
}


// /work/main/warpcrack/window/rk4.py:48
static wp::float32 add_shear_pull_0(
    wp::float32 var_pull,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::int32 var_src,
    wp::int32 var_e,
    wp::int32 var_sk,
    wp::uint8 var_b,
    wp::float32 var_u_here,
    bool var_has_left,
    bool var_has_right)
{
    //---------
    // primal vars
    bool var_0;
    const wp::uint8 var_1 = 2;
    wp::uint8 var_2;
    const wp::int32 var_3 = 0;
    wp::uint8 var_4;
    bool var_5;
    const bool var_6 = true;
    wp::int32 var_7;
    wp::int32 var_8;
    wp::float32* var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 1;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    bool var_15;
    wp::int32 var_16;
    wp::uint8* var_17;
    wp::uint8 var_18;
    const wp::int32 var_19 = 1;
    wp::uint8 var_20;
    const wp::int32 var_21 = 0;
    wp::uint8 var_22;
    bool var_23;
    const bool var_24 = true;
    wp::int32 var_25;
    wp::int32 var_26;
    wp::float32* var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 1;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    //---------
    // forward
    // def add_shear_pull(pull: wp.float32, scratch: wp.array(dtype=wp.float32), window_bonds: wp.array(dtype=wp.uint8),       <L 49>
    // if has_right:                                                                          <L 53>
    var_0 = wp::copy(var_has_right);
    if (var_0) {
        // if (b & BOND_RIGHT) != wp.uint8(0):                                                <L 54>
        var_2 = wp::bit_and(var_b, var_1);
        var_4 = wp::uint8(var_3);
        var_5 = (var_2 != var_4);
        if (var_5) {
            // pull = spring_pull(pull, True, scratch[src + e + sk], u_here)                  <L 55>
            var_7 = wp::add(var_src, var_e);
            var_8 = wp::add(var_7, var_sk);
            var_9 = wp::address(var_scratch, var_8);
            var_12 = wp::load(var_9, var_scratch, var_11);
            var_10 = spring_pull_0(var_pull, var_6, var_12, var_u_here);
        }
        var_13 = wp::where(var_5, var_10, var_pull);
    }
    var_14 = wp::where(var_0, var_13, var_pull);
    // if has_left:                                                                           <L 56>
    var_15 = wp::copy(var_has_left);
    if (var_15) {
        // if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0):                             <L 57>
        var_16 = wp::sub(var_e, var_sk);
        var_17 = wp::address(var_window_bonds, var_16);
        var_20 = wp::load(var_17, var_window_bonds, var_19);
        var_18 = wp::bit_and(var_20, var_1);
        var_22 = wp::uint8(var_21);
        var_23 = (var_18 != var_22);
        if (var_23) {
            // pull = spring_pull(pull, True, scratch[src + e - sk], u_here)                  <L 58>
            var_25 = wp::add(var_src, var_e);
            var_26 = wp::sub(var_25, var_sk);
            var_27 = wp::address(var_scratch, var_26);
            var_30 = wp::load(var_27, var_scratch, var_29);
            var_28 = spring_pull_0(var_14, var_24, var_30, var_u_here);
        }
        var_31 = wp::where(var_23, var_28, var_14);
    }
    var_32 = wp::where(var_15, var_31, var_14);
    // return pull                                                                            <L 59>
    return var_32;
}


// /work/main/warpcrack/window/rk4.py:25
static void rk4_update_0(
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_stage,
    wp::int32 var_e,
    wp::float32 var_f,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_base,
    wp::int32 var_acc,
    wp::int32 var_rate0,
    wp::float32 var_hf)
{
    //---------
    // primal vars
    wp::int32 var_0;
    wp::float32* var_1;
    wp::float32 var_2;
    const wp::int32 var_3 = 1;
    wp::float32 var_4;
    const wp::int32 var_5 = 0;
    bool var_6;
    wp::int32 var_7;
    wp::int32 var_8;
    const wp::float32 var_9 = 0.5;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::int32 var_14;
    const wp::int32 var_15 = 1;
    bool var_16;
    wp::int32 var_17;
    wp::float32* var_18;
    const wp::float32 var_19 = 2.0;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 1;
    wp::float32 var_24;
    wp::int32 var_25;
    const wp::float32 var_26 = 0.5;
    wp::float32 var_27;
    wp::float32 var_28;
    wp::float32 var_29;
    wp::float32 var_30;
    wp::int32 var_31;
    const wp::int32 var_32 = 2;
    bool var_33;
    wp::int32 var_34;
    wp::float32* var_35;
    const wp::float32 var_36 = 2.0;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::float32 var_39;
    const wp::int32 var_40 = 1;
    wp::float32 var_41;
    wp::int32 var_42;
    wp::float32 var_43;
    wp::float32 var_44;
    wp::int32 var_45;
    const wp::float32 var_46 = 6.0;
    wp::float32 var_47;
    wp::float32 var_48;
    wp::int32 var_49;
    wp::float32* var_50;
    wp::float32 var_51;
    const wp::int32 var_52 = 1;
    wp::float32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    wp::int32 var_56;
    //---------
    // forward
    // def rk4_update(scratch: wp.array(dtype=wp.float32), stage: int, e: int, f: wp.float32, src: int, dst: int,       <L 26>
    // u0 = scratch[base + e]                                                                 <L 33>
    var_0 = wp::add(var_base, var_e);
    var_1 = wp::address(var_scratch, var_0);
    var_4 = wp::load(var_1, var_scratch, var_3);
    var_2 = wp::copy(var_4);
    // if stage == 0:                                                                         <L 34>
    var_6 = (var_stage == var_5);
    if (var_6) {
        // scratch[acc + e] = f                                                               <L 35>
        var_7 = wp::add(var_acc, var_e);
        wp::array_store(var_scratch, var_7, var_f);
        // scratch[rate0 + e] = f                                                             <L 36>
        var_8 = wp::add(var_rate0, var_e);
        wp::array_store(var_scratch, var_8, var_f);
        // scratch[dst + e] = u0 + wp.float32(0.5) * hf * f                                   <L 37>
        var_10 = wp::float32(var_9);
        var_11 = wp::mul(var_10, var_hf);
        var_12 = wp::mul(var_11, var_f);
        var_13 = wp::add(var_2, var_12);
        var_14 = wp::add(var_dst, var_e);
        wp::array_store(var_scratch, var_14, var_13);
    }
    else {
        // elif stage == 1:                                                                   <L 38>
        var_16 = (var_stage == var_15);
        if (var_16) {
            // scratch[acc + e] = scratch[acc + e] + wp.float32(2.0) * f                      <L 39>
            var_17 = wp::add(var_acc, var_e);
            var_18 = wp::address(var_scratch, var_17);
            var_20 = wp::float32(var_19);
            var_21 = wp::mul(var_20, var_f);
            var_24 = wp::load(var_18, var_scratch, var_23);
            var_22 = wp::add(var_24, var_21);
            var_25 = wp::add(var_acc, var_e);
            wp::array_store(var_scratch, var_25, var_22);
            // scratch[dst + e] = u0 + wp.float32(0.5) * hf * f                               <L 40>
            var_27 = wp::float32(var_26);
            var_28 = wp::mul(var_27, var_hf);
            var_29 = wp::mul(var_28, var_f);
            var_30 = wp::add(var_2, var_29);
            var_31 = wp::add(var_dst, var_e);
            wp::array_store(var_scratch, var_31, var_30);
        }
        else {
            // elif stage == 2:                                                               <L 41>
            var_33 = (var_stage == var_32);
            if (var_33) {
                // scratch[acc + e] = scratch[acc + e] + wp.float32(2.0) * f                  <L 42>
                var_34 = wp::add(var_acc, var_e);
                var_35 = wp::address(var_scratch, var_34);
                var_37 = wp::float32(var_36);
                var_38 = wp::mul(var_37, var_f);
                var_41 = wp::load(var_35, var_scratch, var_40);
                var_39 = wp::add(var_41, var_38);
                var_42 = wp::add(var_acc, var_e);
                wp::array_store(var_scratch, var_42, var_39);
                // scratch[dst + e] = u0 + hf * f                                             <L 43>
                var_43 = wp::mul(var_hf, var_f);
                var_44 = wp::add(var_2, var_43);
                var_45 = wp::add(var_dst, var_e);
                wp::array_store(var_scratch, var_45, var_44);
            }
            else {
                // scratch[dst + e] = u0 + hf / wp.float32(6.0) * (scratch[acc + e] + f)       <L 45>
                var_47 = wp::float32(var_46);
                var_48 = wp::div(var_hf, var_47);
                var_49 = wp::add(var_acc, var_e);
                var_50 = wp::address(var_scratch, var_49);
                var_53 = wp::load(var_50, var_scratch, var_52);
                var_51 = wp::add(var_53, var_f);
                var_54 = wp::mul(var_48, var_51);
                var_55 = wp::add(var_2, var_54);
                var_56 = wp::add(var_dst, var_e);
                wp::array_store(var_scratch, var_56, var_55);
            }
        }
    }
}


// /work/main/warpcrack/window/rk4.py:121
static void bead_rk4_stage_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_stage,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_base,
    wp::int32 var_acc,
    wp::int32 var_rate0,
    wp::float32 var_hf,
    wp::float32 var_top,
    wp::float32 var_top_rate,
    wp::float32 var_relax_rate)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    wp::int32 var_8;
    wp::int32* var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    wp::int32 var_12;
    wp::int32 var_13;
    wp::int32* var_14;
    const wp::int32 var_15 = 1;
    wp::int32 var_16;
    wp::int32 var_17;
    wp::int32* var_18;
    wp::range_t var_19;
    wp::int32 var_20;
    wp::int32 var_21;
    bool var_22;
    wp::int32* var_23;
    bool var_24;
    wp::int32 var_25;
    wp::int32* var_26;
    bool var_27;
    wp::int32 var_28;
    wp::int32 var_29;
    bool var_30;
    wp::int32* var_31;
    bool var_32;
    wp::int32 var_33;
    bool var_34;
    wp::int32* var_35;
    bool var_36;
    wp::int32 var_37;
    wp::int32* var_38;
    wp::int32* var_39;
    wp::range_t var_40;
    wp::int32 var_41;
    wp::int32 var_42;
    wp::int32 var_43;
    wp::int32 var_44;
    wp::int32 var_45;
    bool var_46;
    const wp::int32 var_47 = 0;
    bool var_48;
    const wp::int32 var_49 = 1;
    wp::int32 var_50;
    bool var_51;
    const wp::int32 var_52 = 0;
    bool var_53;
    const wp::int32 var_54 = 0;
    bool var_55;
    const wp::float32 var_56 = 0.0;
    wp::float32 var_57;
    wp::float32 var_58;
    wp::int32 var_59;
    const wp::int32 var_60 = 3;
    bool var_61;
    const wp::int32 var_62 = 0;
    bool var_63;
    const wp::float32 var_64 = 0.0;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::int32 var_67;
    wp::int32 var_68;
    wp::float32* var_69;
    wp::float32 var_70;
    const wp::int32 var_71 = 1;
    wp::float32 var_72;
    wp::float32 var_73;
    const wp::int32 var_74 = 2;
    wp::int32 var_75;
    bool var_76;
    wp::int32 var_77;
    wp::int32 var_78;
    wp::float32* var_79;
    wp::float32 var_80;
    const wp::int32 var_81 = 1;
    wp::float32 var_82;
    wp::float32 var_83;
    const wp::float32 var_84 = 0.0;
    wp::float32 var_85;
    const wp::int32 var_86 = 1;
    bool var_87;
    wp::int32 var_88;
    wp::int32 var_89;
    wp::float32* var_90;
    wp::float32 var_91;
    const wp::int32 var_92 = 1;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::uint8* var_95;
    wp::uint8 var_96;
    const wp::int32 var_97 = 1;
    wp::uint8 var_98;
    const wp::float32 var_99 = 0.0;
    wp::float32 var_100;
    const wp::uint8 var_101 = 1;
    wp::uint8 var_102;
    const wp::int32 var_103 = 0;
    wp::uint8 var_104;
    bool var_105;
    wp::float32 var_106;
    wp::int32 var_107;
    wp::uint8* var_108;
    wp::uint8 var_109;
    const wp::int32 var_110 = 1;
    wp::uint8 var_111;
    const wp::int32 var_112 = 0;
    wp::uint8 var_113;
    bool var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    wp::float32 var_117;
    //---------
    // forward
    // def bead_rk4_stage(                                                                    <L 122>
    // rows = w.rows                                                                          <L 142>
    var_0 = &((var_w).rows);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // sj = w.sj                                                                              <L 143>
    var_3 = &((var_w).sj);
    var_5 = wp::load(var_3);
    var_4 = wp::copy(var_5);
    // sk = w.sk                                                                              <L 144>
    var_6 = &((var_w).sk);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 145>
    var_9 = &((var_w).first);
    var_10 = &((var_lanes).lane_col);
    var_12 = wp::load(var_9);
    var_13 = wp::load(var_10);
    var_11 = wp::add(var_12, var_13);
    var_14 = &((var_w).last);
    var_17 = wp::load(var_14);
    var_16 = wp::add(var_17, var_15);
    var_18 = &((var_lanes).col_lanes);
    var_20 = wp::load(var_18);
    var_19 = wp::range(var_11, var_16, var_20);
    start_for_0:;
        if (iter_cmp(var_19) == 0) goto end_for_0;
        var_21 = wp::iter_next(var_19);
        // coupled = i >= w.lo and i <= w.hi                                                  <L 146>
        var_23 = &((var_w).lo);
        var_25 = wp::load(var_23);
        var_24 = (var_21 >= var_25);
        var_22 = var_24;
        if (var_22) {
            var_26 = &((var_w).hi);
            var_28 = wp::load(var_26);
            var_27 = (var_21 <= var_28);
            var_22 = var_22 && var_27;
        }
        // cb = column_start(w, i)                                                            <L 147>
        var_29 = column_start_0(var_w, var_21);
        // has_right = coupled and i < w.last                                                 <L 148>
        var_30 = var_22;
        if (var_30) {
            var_31 = &((var_w).last);
            var_33 = wp::load(var_31);
            var_32 = (var_21 < var_33);
            var_30 = var_30 && var_32;
        }
        // has_left = coupled and i > w.first                                                 <L 149>
        var_34 = var_22;
        if (var_34) {
            var_35 = &((var_w).first);
            var_37 = wp::load(var_35);
            var_36 = (var_21 > var_37);
            var_34 = var_34 && var_36;
        }
        // for j in range(lanes.lane_row, rows, lanes.row_lanes):                             <L 150>
        var_38 = &((var_lanes).lane_row);
        var_39 = &((var_lanes).row_lanes);
        var_41 = wp::load(var_38);
        var_42 = wp::load(var_39);
        var_40 = wp::range(var_41, var_1, var_42);
        start_for_2:;
            if (iter_cmp(var_40) == 0) goto end_for_2;
            var_43 = wp::iter_next(var_40);
            // e = cb + j * sj                                                                <L 151>
            var_44 = wp::mul(var_43, var_4);
            var_45 = wp::add(var_29, var_44);
            // if j == 0 or j == rows - 1:  # the boundary rows move as prescribed            <L 152>
            var_48 = (var_43 == var_47);
            var_46 = var_48;
            if (!var_46) {
                var_50 = wp::sub(var_1, var_49);
                var_51 = (var_43 == var_50);
                var_46 = var_46 || var_51;
            }
            if (var_46) {
                // if stage == 0:                                                             <L 153>
                var_53 = (var_stage == var_52);
                if (var_53) {
                    // scratch[rate0 + e] = wp.where(j == 0, wp.float32(0.0), top_rate)       <L 154>
                    var_55 = (var_43 == var_54);
                    var_57 = wp::float32(var_56);
                    var_58 = wp::where(var_55, var_57, var_top_rate);
                    var_59 = wp::add(var_rate0, var_45);
                    wp::array_store(var_scratch, var_59, var_58);
                }
                // if stage == 3:                                                             <L 155>
                var_61 = (var_stage == var_60);
                if (var_61) {
                    // scratch[dst + e] = wp.where(j == 0, wp.float32(0.0), top)              <L 156>
                    var_63 = (var_43 == var_62);
                    var_65 = wp::float32(var_64);
                    var_66 = wp::where(var_63, var_65, var_top);
                    var_67 = wp::add(var_dst, var_45);
                    wp::array_store(var_scratch, var_67, var_66);
                }
                // continue                                                                   <L 157>
                goto start_for_2;
            }
            // u_here = scratch[src + e]                                                      <L 158>
            var_68 = wp::add(var_src, var_45);
            var_69 = wp::address(var_scratch, var_68);
            var_72 = wp::load(var_69, var_scratch, var_71);
            var_70 = wp::copy(var_72);
            // u_above = top                                                                  <L 159>
            var_73 = wp::copy(var_top);
            // if j + 2 < rows:                                                               <L 160>
            var_75 = wp::add(var_43, var_74);
            var_76 = (var_75 < var_1);
            if (var_76) {
                // u_above = scratch[src + e + sj]                                            <L 161>
                var_77 = wp::add(var_src, var_45);
                var_78 = wp::add(var_77, var_4);
                var_79 = wp::address(var_scratch, var_78);
                var_82 = wp::load(var_79, var_scratch, var_81);
                var_80 = wp::copy(var_82);
            }
            var_83 = wp::where(var_76, var_80, var_73);
            // u_below = wp.float32(0.0)                                                      <L 162>
            var_85 = wp::float32(var_84);
            // if j > 1:                                                                      <L 163>
            var_87 = (var_43 > var_86);
            if (var_87) {
                // u_below = scratch[src + e - sj]                                            <L 164>
                var_88 = wp::add(var_src, var_45);
                var_89 = wp::sub(var_88, var_4);
                var_90 = wp::address(var_scratch, var_89);
                var_93 = wp::load(var_90, var_scratch, var_92);
                var_91 = wp::copy(var_93);
            }
            var_94 = wp::where(var_87, var_91, var_85);
            // b = window_bonds[e]                                                            <L 165>
            var_95 = wp::address(var_window_bonds, var_45);
            var_98 = wp::load(var_95, var_window_bonds, var_97);
            var_96 = wp::copy(var_98);
            // pull = spring_pull(wp.float32(0.0), (b & BOND_UP) != wp.uint8(0), u_above, u_here)       <L 166>
            var_100 = wp::float32(var_99);
            var_102 = wp::bit_and(var_96, var_101);
            var_104 = wp::uint8(var_103);
            var_105 = (var_102 != var_104);
            var_106 = spring_pull_0(var_100, var_105, var_83, var_70);
            // pull = spring_pull(pull, (window_bonds[e - sj] & BOND_UP) != wp.uint8(0), u_below, u_here)       <L 167>
            var_107 = wp::sub(var_45, var_4);
            var_108 = wp::address(var_window_bonds, var_107);
            var_111 = wp::load(var_108, var_window_bonds, var_110);
            var_109 = wp::bit_and(var_111, var_101);
            var_113 = wp::uint8(var_112);
            var_114 = (var_109 != var_113);
            var_115 = spring_pull_0(var_106, var_114, var_94, var_70);
            // pull = add_shear_pull(pull, scratch, window_bonds, src, e, sk, b, u_here, has_left, has_right)       <L 168>
            var_116 = add_shear_pull_0(var_115, var_scratch, var_window_bonds, var_src, var_45, var_7, var_96, var_70, var_34, var_30);
            // rk4_update(scratch, stage, e, relax_rate * pull, src, dst, base, acc, rate0, hf)       <L 169>
            var_117 = wp::mul(var_relax_rate, var_116);
            rk4_update_0(var_scratch, var_stage, var_45, var_117, var_src, var_dst, var_base, var_acc, var_rate0, var_hf);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
}


// /work/main/warpcrack/breaking.py:89
static wp::float32 break_threshold_0(
    DeviceBreakRule_568f7c6a var_rule)
{
    //---------
    // primal vars
    wp::float32* var_0;
    wp::float32* var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    //---------
    // forward
    // def break_threshold(rule: DeviceBreakRule) -> wp.float32:                              <L 90>
    // return rule.strain_critical - rule.strain_tolerance                                    <L 92>
    var_0 = &((var_rule).strain_critical);
    var_1 = &((var_rule).strain_tolerance);
    var_3 = wp::load(var_0);
    var_4 = wp::load(var_1);
    var_2 = wp::sub(var_3, var_4);
    return var_2;
}


// /work/main/warpcrack/breaking.py:216
static bool is_breakable_0(
    wp::int32 var_j,
    wp::int32 var_is_vertical,
    wp::int32 var_breakable_row)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const bool var_2 = true;
    bool var_3;
    const wp::int32 var_4 = 1;
    bool var_5;
    bool var_6;
    //---------
    // forward
    // def is_breakable(j: int, is_vertical: int, breakable_row: int) -> bool:                <L 217>
    // if breakable_row < 0:                                                                  <L 219>
    var_1 = (var_breakable_row < var_0);
    if (var_1) {
        // return True                                                                        <L 220>
        return var_2;
    }
    // return is_vertical == 1 and j == breakable_row                                         <L 221>
    var_5 = (var_is_vertical == var_4);
    var_3 = var_5;
    if (var_3) {
        var_6 = (var_j == var_breakable_row);
        var_3 = var_3 && var_6;
    }
    return var_3;
}


// /work/main/warpcrack/breaking.py:95
static wp::float32 spring_strain_0(
    wp::float32 var_u_low,
    wp::float32 var_u_high,
    wp::float32 var_inv_spacing)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    //---------
    // forward
    // def spring_strain(u_low: wp.float32, u_high: wp.float32, inv_spacing: wp.float32) -> wp.float32:       <L 96>
    // return (u_high - u_low) * inv_spacing                                                  <L 100>
    var_0 = wp::sub(var_u_high, var_u_low);
    var_1 = wp::mul(var_0, var_inv_spacing);
    return var_1;
}


// /work/main/warpcrack/breaking.py:244
static wp::float32 quadratic_crossing_0(
    wp::float32 var_e0,
    wp::float32 var_de0,
    wp::float32 var_e1,
    wp::float32 var_target)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    const wp::float32 var_7 = 4.0;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    const wp::float32 var_12 = 0.0;
    wp::float32 var_13;
    bool var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::float32 var_17 = 0.0;
    wp::float32 var_18;
    bool var_19;
    const wp::float32 var_20 = 2.0;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    bool var_24;
    const wp::float32 var_25 = 0.0;
    wp::float32 var_26;
    bool var_27;
    const wp::float32 var_28 = 1.0;
    wp::float32 var_29;
    bool var_30;
    //---------
    // forward
    // def quadratic_crossing(e0: wp.float32, de0: wp.float32, e1: wp.float32, target: wp.float32) -> wp.float32:       <L 245>
    // chord = (target - e0) / (e1 - e0)                                                      <L 253>
    var_0 = wp::sub(var_target, var_e0);
    var_1 = wp::sub(var_e1, var_e0);
    var_2 = wp::div(var_0, var_1);
    // q = e1 - e0 - de0  # curvature term: e(s) = e0 + de0 s + q s^2                         <L 254>
    var_3 = wp::sub(var_e1, var_e0);
    var_4 = wp::sub(var_3, var_de0);
    // rise = target - e0                                                                     <L 255>
    var_5 = wp::sub(var_target, var_e0);
    // disc = de0 * de0 + wp.float32(4.0) * q * rise                                          <L 256>
    var_6 = wp::mul(var_de0, var_de0);
    var_8 = wp::float32(var_7);
    var_9 = wp::mul(var_8, var_4);
    var_10 = wp::mul(var_9, var_5);
    var_11 = wp::add(var_6, var_10);
    // if disc < wp.float32(0.0):                                                             <L 257>
    var_13 = wp::float32(var_12);
    var_14 = (var_11 < var_13);
    if (var_14) {
        // return chord                                                                       <L 258>
        return var_2;
    }
    // denom = de0 + wp.sqrt(disc)                                                            <L 259>
    var_15 = wp::sqrt(var_11);
    var_16 = wp::add(var_de0, var_15);
    // if denom <= wp.float32(0.0):                                                           <L 260>
    var_18 = wp::float32(var_17);
    var_19 = (var_16 <= var_18);
    if (var_19) {
        // return chord                                                                       <L 261>
        return var_2;
    }
    // s = wp.float32(2.0) * rise / denom                                                     <L 262>
    var_21 = wp::float32(var_20);
    var_22 = wp::mul(var_21, var_5);
    var_23 = wp::div(var_22, var_16);
    // if s > wp.float32(0.0) and s <= wp.float32(1.0):                                       <L 263>
    var_26 = wp::float32(var_25);
    var_27 = (var_23 > var_26);
    var_24 = var_27;
    if (var_24) {
        var_29 = wp::float32(var_28);
        var_30 = (var_23 <= var_29);
        var_24 = var_24 && var_30;
    }
    if (var_24) {
        // return s                                                                           <L 264>
        return var_23;
    }
    // return chord                                                                           <L 265>
    return var_2;
}


// /work/main/warpcrack/window/rk4.py:172
static wp::vec_t<3, wp::float32> window_crossings_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_trial,
    wp::int32 var_base,
    wp::int32 var_rate0,
    wp::float32 var_hf,
    DeviceBreakRule_568f7c6a var_rule)
{
    //---------
    // primal vars
    wp::float32* var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    wp::int32 var_5;
    wp::float32* var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32* var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    const wp::float32 var_13 = 2.0;
    wp::float32 var_14;
    const wp::float32 var_15 = 0.0;
    wp::float32 var_16;
    const wp::float32 var_17 = 0.0;
    wp::float32 var_18;
    wp::int32* var_19;
    wp::int32 var_20;
    wp::int32 var_21;
    wp::int32* var_22;
    wp::int32 var_23;
    wp::int32 var_24;
    wp::int32* var_25;
    wp::int32 var_26;
    wp::int32 var_27;
    wp::int32* var_28;
    wp::int32* var_29;
    wp::int32 var_30;
    wp::int32 var_31;
    wp::int32 var_32;
    wp::int32* var_33;
    const wp::int32 var_34 = 1;
    wp::int32 var_35;
    wp::int32 var_36;
    wp::int32* var_37;
    wp::range_t var_38;
    wp::int32 var_39;
    wp::int32 var_40;
    wp::int32 var_41;
    wp::int32* var_42;
    wp::int32* var_43;
    wp::range_t var_44;
    wp::int32 var_45;
    wp::int32 var_46;
    wp::int32 var_47;
    wp::int32 var_48;
    wp::int32 var_49;
    wp::int32 var_50;
    wp::float32* var_51;
    wp::float32 var_52;
    const wp::int32 var_53 = 1;
    wp::float32 var_54;
    bool var_55;
    bool var_56;
    bool var_57;
    wp::float32 var_58;
    wp::float32* var_59;
    bool var_60;
    wp::float32 var_61;
    const wp::float32 var_62 = 1.0;
    wp::float32 var_63;
    wp::float32 var_64;
    wp::uint8* var_65;
    wp::uint8 var_66;
    const wp::int32 var_67 = 1;
    wp::uint8 var_68;
    bool var_69;
    const wp::int32 var_70 = 1;
    wp::int32 var_71;
    bool var_72;
    const wp::uint8 var_73 = 1;
    wp::uint8 var_74;
    const wp::int32 var_75 = 0;
    wp::uint8 var_76;
    bool var_77;
    const wp::int32 var_78 = 1;
    bool var_79;
    wp::int32 var_80;
    wp::int32 var_81;
    wp::float32* var_82;
    wp::float32 var_83;
    const wp::int32 var_84 = 1;
    wp::float32 var_85;
    bool var_86;
    const wp::float32 var_87 = 1.0;
    wp::float32 var_88;
    bool var_89;
    wp::int32 var_90;
    wp::float32* var_91;
    wp::int32 var_92;
    wp::int32 var_93;
    wp::float32* var_94;
    wp::float32 var_95;
    const wp::int32 var_96 = 1;
    wp::float32 var_97;
    const wp::int32 var_98 = 1;
    wp::float32 var_99;
    wp::int32 var_100;
    wp::int32 var_101;
    wp::float32* var_102;
    wp::int32 var_103;
    wp::float32* var_104;
    wp::float32 var_105;
    const wp::int32 var_106 = 1;
    wp::float32 var_107;
    const wp::int32 var_108 = 1;
    wp::float32 var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    wp::float32 var_112;
    wp::float32 var_113;
    wp::float32 var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    wp::float32 var_117;
    wp::float32 var_118;
    wp::int32* var_119;
    bool var_120;
    wp::int32 var_121;
    bool var_122;
    wp::int32 var_123;
    wp::uint8* var_124;
    const wp::uint8 var_125 = 2;
    wp::uint8 var_126;
    const wp::int32 var_127 = 1;
    wp::uint8 var_128;
    const wp::int32 var_129 = 0;
    wp::uint8 var_130;
    bool var_131;
    const wp::int32 var_132 = 0;
    bool var_133;
    wp::int32 var_134;
    wp::int32 var_135;
    wp::float32* var_136;
    wp::float32 var_137;
    const wp::int32 var_138 = 1;
    wp::float32 var_139;
    wp::float32 var_140;
    bool var_141;
    const wp::float32 var_142 = 1.0;
    wp::float32 var_143;
    wp::float32 var_144;
    bool var_145;
    wp::float32 var_146;
    wp::int32 var_147;
    wp::int32 var_148;
    wp::float32* var_149;
    wp::int32 var_150;
    wp::float32* var_151;
    wp::float32 var_152;
    const wp::int32 var_153 = 1;
    wp::float32 var_154;
    const wp::int32 var_155 = 1;
    wp::float32 var_156;
    wp::float32 var_157;
    wp::float32 var_158;
    wp::int32 var_159;
    wp::float32* var_160;
    wp::int32 var_161;
    wp::int32 var_162;
    wp::float32* var_163;
    wp::float32 var_164;
    const wp::int32 var_165 = 1;
    wp::float32 var_166;
    const wp::int32 var_167 = 1;
    wp::float32 var_168;
    wp::float32 var_169;
    wp::float32 var_170;
    wp::float32 var_171;
    wp::float32 var_172;
    wp::float32 var_173;
    wp::float32 var_174;
    wp::float32 var_175;
    wp::float32 var_176;
    wp::float32 var_177;
    wp::float32 var_178;
    wp::float32 var_179;
    wp::float32 var_180;
    wp::float32 var_181;
    wp::float32 var_182;
    wp::float32 var_183;
    wp::float32 var_184;
    wp::float32 var_185;
    wp::float32 var_186;
    wp::float32 var_187;
    wp::float32 var_188;
    wp::float32 var_189;
    wp::float32 var_190;
    wp::vec_t<3, wp::float32> var_191;
    //---------
    // forward
    // def window_crossings(                                                                  <L 173>
    // strain_critical = rule.strain_critical                                                 <L 190>
    var_0 = &((var_rule).strain_critical);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // breakable_row = rule.breakable_row                                                     <L 191>
    var_3 = &((var_rule).breakable_row);
    var_5 = wp::load(var_3);
    var_4 = wp::copy(var_5);
    // inv_spacing = rule.inv_spacing                                                         <L 192>
    var_6 = &((var_rule).inv_spacing);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // over = strain_critical + rule.strain_tolerance                                         <L 193>
    var_9 = &((var_rule).strain_tolerance);
    var_11 = wp::load(var_9);
    var_10 = wp::add(var_1, var_11);
    // threshold = break_threshold(rule)                                                      <L 194>
    var_12 = break_threshold_0(var_rule);
    // crossing = wp.float32(2.0)                                                             <L 195>
    var_14 = wp::float32(var_13);
    // at_critical = wp.float32(0.0)                                                          <L 196>
    var_16 = wp::float32(var_15);
    // unstable = wp.float32(0.0)                                                             <L 197>
    var_18 = wp::float32(var_17);
    // rows = w.rows                                                                          <L 198>
    var_19 = &((var_w).rows);
    var_21 = wp::load(var_19);
    var_20 = wp::copy(var_21);
    // sj = w.sj                                                                              <L 199>
    var_22 = &((var_w).sj);
    var_24 = wp::load(var_22);
    var_23 = wp::copy(var_24);
    // sk = w.sk                                                                              <L 200>
    var_25 = &((var_w).sk);
    var_27 = wp::load(var_25);
    var_26 = wp::copy(var_27);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 201>
    var_28 = &((var_w).first);
    var_29 = &((var_lanes).lane_col);
    var_31 = wp::load(var_28);
    var_32 = wp::load(var_29);
    var_30 = wp::add(var_31, var_32);
    var_33 = &((var_w).last);
    var_36 = wp::load(var_33);
    var_35 = wp::add(var_36, var_34);
    var_37 = &((var_lanes).col_lanes);
    var_39 = wp::load(var_37);
    var_38 = wp::range(var_30, var_35, var_39);
    start_for_0:;
        if (iter_cmp(var_38) == 0) goto end_for_0;
        var_40 = wp::iter_next(var_38);
        // cb = column_start(w, i)                                                            <L 202>
        var_41 = column_start_0(var_w, var_40);
        // for j in range(lanes.lane_row, rows, lanes.row_lanes):                             <L 203>
        var_42 = &((var_lanes).lane_row);
        var_43 = &((var_lanes).row_lanes);
        var_45 = wp::load(var_42);
        var_46 = wp::load(var_43);
        var_44 = wp::range(var_45, var_20, var_46);
        start_for_2:;
            if (iter_cmp(var_44) == 0) goto end_for_2;
            var_47 = wp::iter_next(var_44);
            // e = cb + j * sj                                                                <L 204>
            var_48 = wp::mul(var_47, var_23);
            var_49 = wp::add(var_41, var_48);
            // u1 = scratch[trial + e]                                                        <L 205>
            var_50 = wp::add(var_trial, var_49);
            var_51 = wp::address(var_scratch, var_50);
            var_54 = wp::load(var_51, var_scratch, var_53);
            var_52 = wp::copy(var_54);
            // if not wp.isfinite(u1) or wp.abs(u1) > rule.displacement_bound:                <L 206>
            var_56 = wp::isfinite(var_52);
            var_57 = wp::unot(var_56);
            var_55 = var_57;
            if (!var_55) {
                var_58 = wp::abs(var_52);
                var_59 = &((var_rule).displacement_bound);
                var_61 = wp::load(var_59);
                var_60 = (var_58 > var_61);
                var_55 = var_55 || var_60;
            }
            if (var_55) {
                // unstable = wp.float32(1.0)                                                 <L 207>
                var_63 = wp::float32(var_62);
            }
            var_64 = wp::where(var_55, var_63, var_18);
            // b = window_bonds[e]                                                            <L 208>
            var_65 = wp::address(var_window_bonds, var_49);
            var_68 = wp::load(var_65, var_window_bonds, var_67);
            var_66 = wp::copy(var_68);
            // if j + 1 < rows and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):       <L 209>
            var_71 = wp::add(var_47, var_70);
            var_72 = (var_71 < var_20);
            var_69 = var_72;
            if (var_69) {
                var_74 = wp::bit_and(var_66, var_73);
                var_76 = wp::uint8(var_75);
                var_77 = (var_74 != var_76);
                var_69 = var_69 && var_77;
            }
            if (var_69) {
                var_79 = is_breakable_0(var_47, var_78, var_4);
                var_69 = var_69 && var_79;
            }
            if (var_69) {
                // e1 = spring_strain(u1, scratch[trial + e + sj], inv_spacing)               <L 210>
                var_80 = wp::add(var_trial, var_49);
                var_81 = wp::add(var_80, var_23);
                var_82 = wp::address(var_scratch, var_81);
                var_85 = wp::load(var_82, var_scratch, var_84);
                var_83 = spring_strain_0(var_52, var_85, var_7);
                // if e1 >= threshold:                                                        <L 211>
                var_86 = (var_83 >= var_12);
                if (var_86) {
                    // at_critical = wp.float32(1.0)                                          <L 212>
                    var_88 = wp::float32(var_87);
                    // if e1 > over:                                                          <L 213>
                    var_89 = (var_83 > var_10);
                    if (var_89) {
                        // e0 = spring_strain(scratch[base + e], scratch[base + e + sj], inv_spacing)       <L 214>
                        var_90 = wp::add(var_base, var_49);
                        var_91 = wp::address(var_scratch, var_90);
                        var_92 = wp::add(var_base, var_49);
                        var_93 = wp::add(var_92, var_23);
                        var_94 = wp::address(var_scratch, var_93);
                        var_97 = wp::load(var_91, var_scratch, var_96);
                        var_99 = wp::load(var_94, var_scratch, var_98);
                        var_95 = spring_strain_0(var_97, var_99, var_7);
                        // de0 = hf * (scratch[rate0 + e + sj] - scratch[rate0 + e]) * inv_spacing       <L 215>
                        var_100 = wp::add(var_rate0, var_49);
                        var_101 = wp::add(var_100, var_23);
                        var_102 = wp::address(var_scratch, var_101);
                        var_103 = wp::add(var_rate0, var_49);
                        var_104 = wp::address(var_scratch, var_103);
                        var_107 = wp::load(var_102, var_scratch, var_106);
                        var_109 = wp::load(var_104, var_scratch, var_108);
                        var_105 = wp::sub(var_107, var_109);
                        var_110 = wp::mul(var_hf, var_105);
                        var_111 = wp::mul(var_110, var_7);
                        // crossing = wp.min(crossing, quadratic_crossing(e0, de0, e1, strain_critical))       <L 216>
                        var_112 = quadratic_crossing_0(var_95, var_111, var_83, var_1);
                        var_113 = wp::min(var_14, var_112);
                    }
                    var_114 = wp::where(var_89, var_113, var_14);
                }
                var_115 = wp::where(var_86, var_114, var_14);
                var_116 = wp::where(var_86, var_88, var_16);
            }
            var_117 = wp::where(var_69, var_115, var_14);
            var_118 = wp::where(var_69, var_116, var_16);
            // if i > w.first:                                                                <L 217>
            var_119 = &((var_w).first);
            var_121 = wp::load(var_119);
            var_120 = (var_40 > var_121);
            if (var_120) {
                // if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):       <L 218>
                var_123 = wp::sub(var_49, var_26);
                var_124 = wp::address(var_window_bonds, var_123);
                var_128 = wp::load(var_124, var_window_bonds, var_127);
                var_126 = wp::bit_and(var_128, var_125);
                var_130 = wp::uint8(var_129);
                var_131 = (var_126 != var_130);
                var_122 = var_131;
                if (var_122) {
                    var_133 = is_breakable_0(var_47, var_132, var_4);
                    var_122 = var_122 && var_133;
                }
                if (var_122) {
                    // e1 = spring_strain(scratch[trial + e - sk], u1, inv_spacing)           <L 219>
                    var_134 = wp::add(var_trial, var_49);
                    var_135 = wp::sub(var_134, var_26);
                    var_136 = wp::address(var_scratch, var_135);
                    var_139 = wp::load(var_136, var_scratch, var_138);
                    var_137 = spring_strain_0(var_139, var_52, var_7);
                    // if wp.abs(e1) >= threshold:                                            <L 220>
                    var_140 = wp::abs(var_137);
                    var_141 = (var_140 >= var_12);
                    if (var_141) {
                        // at_critical = wp.float32(1.0)                                      <L 221>
                        var_143 = wp::float32(var_142);
                        // if wp.abs(e1) > over:                                              <L 222>
                        var_144 = wp::abs(var_137);
                        var_145 = (var_144 > var_10);
                        if (var_145) {
                            // side = wp.sign(e1)                                             <L 223>
                            var_146 = wp::sign(var_137);
                            // e0 = side * spring_strain(scratch[base + e - sk], scratch[base + e], inv_spacing)       <L 224>
                            var_147 = wp::add(var_base, var_49);
                            var_148 = wp::sub(var_147, var_26);
                            var_149 = wp::address(var_scratch, var_148);
                            var_150 = wp::add(var_base, var_49);
                            var_151 = wp::address(var_scratch, var_150);
                            var_154 = wp::load(var_149, var_scratch, var_153);
                            var_156 = wp::load(var_151, var_scratch, var_155);
                            var_152 = spring_strain_0(var_154, var_156, var_7);
                            var_157 = wp::mul(var_146, var_152);
                            // de0 = side * hf * (scratch[rate0 + e] - scratch[rate0 + e - sk]) * inv_spacing       <L 225>
                            var_158 = wp::mul(var_146, var_hf);
                            var_159 = wp::add(var_rate0, var_49);
                            var_160 = wp::address(var_scratch, var_159);
                            var_161 = wp::add(var_rate0, var_49);
                            var_162 = wp::sub(var_161, var_26);
                            var_163 = wp::address(var_scratch, var_162);
                            var_166 = wp::load(var_160, var_scratch, var_165);
                            var_168 = wp::load(var_163, var_scratch, var_167);
                            var_164 = wp::sub(var_166, var_168);
                            var_169 = wp::mul(var_158, var_164);
                            var_170 = wp::mul(var_169, var_7);
                            // crossing = wp.min(crossing, quadratic_crossing(e0, de0, side * e1, strain_critical))       <L 226>
                            var_171 = wp::mul(var_146, var_137);
                            var_172 = quadratic_crossing_0(var_157, var_170, var_171, var_1);
                            var_173 = wp::min(var_117, var_172);
                        }
                        var_174 = wp::where(var_145, var_173, var_117);
                        var_175 = wp::where(var_145, var_157, var_95);
                        var_176 = wp::where(var_145, var_170, var_111);
                    }
                    var_177 = wp::where(var_141, var_174, var_117);
                    var_178 = wp::where(var_141, var_143, var_118);
                    var_179 = wp::where(var_141, var_175, var_95);
                    var_180 = wp::where(var_141, var_176, var_111);
                }
                var_181 = wp::where(var_122, var_177, var_117);
                var_182 = wp::where(var_122, var_178, var_118);
                var_183 = wp::where(var_122, var_137, var_83);
                var_184 = wp::where(var_122, var_179, var_95);
                var_185 = wp::where(var_122, var_180, var_111);
            }
            var_186 = wp::where(var_120, var_181, var_117);
            var_187 = wp::where(var_120, var_182, var_118);
            var_188 = wp::where(var_120, var_183, var_83);
            var_189 = wp::where(var_120, var_184, var_95);
            var_190 = wp::where(var_120, var_185, var_111);
            wp::assign(var_14, var_186);
            wp::assign(var_16, var_187);
            wp::assign(var_18, var_64);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
    // return wp.vec3(crossing, at_critical, unstable)                                        <L 227>
    var_191 = wp::vec_t<3, wp::float32>(var_14, var_16, var_18);
    return var_191;
}


// /work/main/warpcrack/window/moves.py:109
static bool flaps_tear_now_0(
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::float64 var_t,
    wp::float64 var_min_step)
{
    //---------
    // primal vars
    wp::array_t<wp::float64>* var_0;
    wp::array_t<wp::float64> var_1;
    wp::float64* var_2;
    wp::float64 var_3;
    const wp::int32 var_4 = 1;
    wp::float64 var_5;
    bool var_6;
    //---------
    // forward
    // def flaps_tear_now(wake: Wake, r: int, t: wp.float64, min_step: wp.float64) -> bool:       <L 110>
    // return t >= wake.failure[r] - min_step                                                 <L 112>
    var_0 = &((var_wake).failure);
    var_1 = wp::load(var_0);
    var_2 = wp::address(var_1, var_r);
    var_5 = wp::load(var_2, var_1, var_4);
    var_3 = wp::sub(var_5, var_min_step);
    var_6 = (var_t >= var_3);
    return var_6;
}


// /work/main/warpcrack/window/moves.py:123
static bool accept_time_0(
    wp::array_t<wp::float64> var_time,
    wp::array_t<wp::float64> var_stop_time,
    wp::array_t<wp::int32> var_stop_reason,
    wp::array_t<wp::int32> var_active,
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::int32 var_lane,
    wp::float64 var_t,
    wp::float64 var_min_step)
{
    //---------
    // primal vars
    bool var_0;
    bool var_1;
    wp::float64* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::float64 var_5;
    bool var_6;
    const wp::int32 var_7 = 0;
    bool var_8;
    wp::float64* var_9;
    bool var_10;
    const wp::int32 var_11 = 1;
    wp::float64 var_12;
    wp::int32* var_13;
    const wp::int32 var_14 = 3;
    wp::int32 var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    bool var_18;
    const wp::int32 var_19 = 0;
    //---------
    // forward
    // def accept_time(time: wp.array(dtype=wp.float64), stop_time: wp.array(dtype=wp.float64),       <L 124>
    // torn = flaps_tear_now(wake, r, t, min_step)  # a parked flap tears at the grip: bulk failure       <L 130>
    var_0 = flaps_tear_now_0(var_wake, var_r, var_t, var_min_step);
    // running = not (t >= stop_time[r] or torn)                                              <L 131>
    var_2 = wp::address(var_stop_time, var_r);
    var_5 = wp::load(var_2, var_stop_time, var_4);
    var_3 = (var_t >= var_5);
    var_1 = var_3;
    if (!var_1) {
        var_1 = var_1 || var_0;
    }
    var_6 = wp::unot(var_1);
    // if lane == 0:                                                                          <L 132>
    var_8 = (var_lane == var_7);
    if (var_8) {
        // time[r] = t                                                                        <L 133>
        wp::array_store(var_time, var_r, var_t);
        // if t >= stop_time[r]:                                                              <L 134>
        var_9 = wp::address(var_stop_time, var_r);
        var_12 = wp::load(var_9, var_stop_time, var_11);
        var_10 = (var_t >= var_12);
        if (var_10) {
            // stop_reason[r] = wp.max(stop_reason[r], STOP_TIME_LIMIT)                       <L 135>
            var_13 = wp::address(var_stop_reason, var_r);
            var_17 = wp::load(var_13, var_stop_reason, var_16);
            var_15 = wp::max(var_17, var_14);
            wp::array_store(var_stop_reason, var_r, var_15);
        }
        // if not running:                                                                    <L 136>
        var_18 = wp::unot(var_6);
        if (var_18) {
            // active[r] = 0                                                                  <L 137>
            wp::array_store(var_active, var_r, var_19);
        }
    }
    // return running                                                                         <L 138>
    return var_6;
}


// /work/main/warpcrack/breaking.py:152
static wp::uint8 break_bead_0(
    wp::int32 var_r,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::float64 var_t,
    wp::uint8 var_b,
    wp::float32 var_strain_up,
    wp::float32 var_strain_right,
    bool var_has_up,
    bool var_has_right,
    wp::int32 var_breakable_row,
    wp::float32 var_threshold,
    wp::int32 var_span,
    EventLog_815d7147 var_events)
{
    //---------
    // primal vars
    wp::uint8 var_0;
    bool var_1;
    const wp::uint8 var_2 = 1;
    wp::uint8 var_3;
    const wp::int32 var_4 = 0;
    wp::uint8 var_5;
    bool var_6;
    const wp::int32 var_7 = 1;
    bool var_8;
    bool var_9;
    const wp::uint8 var_10 = 254;
    wp::uint8 var_11;
    const wp::int32 var_12 = 0;
    wp::uint8 var_13;
    wp::uint8 var_14;
    bool var_15;
    const wp::uint8 var_16 = 2;
    wp::uint8 var_17;
    const wp::int32 var_18 = 0;
    wp::uint8 var_19;
    bool var_20;
    const wp::int32 var_21 = 0;
    bool var_22;
    wp::float32 var_23;
    bool var_24;
    const wp::uint8 var_25 = 253;
    wp::uint8 var_26;
    const wp::int32 var_27 = 1;
    const wp::int32 var_28 = 1;
    wp::uint8 var_29;
    wp::uint8 var_30;
    //---------
    // forward
    // def break_bead(                                                                        <L 153>
    // nb = b                                                                                 <L 174>
    var_0 = wp::copy(var_b);
    // if has_up and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):       <L 175>
    var_1 = var_has_up;
    if (var_1) {
        var_3 = wp::bit_and(var_b, var_2);
        var_5 = wp::uint8(var_4);
        var_6 = (var_3 != var_5);
        var_1 = var_1 && var_6;
    }
    if (var_1) {
        var_8 = is_breakable_0(var_j, var_7, var_breakable_row);
        var_1 = var_1 && var_8;
    }
    if (var_1) {
        // if strain_up >= threshold:                                                         <L 176>
        var_9 = (var_strain_up >= var_threshold);
        if (var_9) {
            // nb = nb & KEEP_ALL_BUT_UP                                                      <L 177>
            var_11 = wp::bit_and(var_0, var_10);
            // record_event(r, j, i, 0, span, t, events)                                      <L 178>
            record_event_0(var_r, var_j, var_i, var_12, var_span, var_t, var_events);
        }
        var_13 = wp::where(var_9, var_11, var_0);
    }
    var_14 = wp::where(var_1, var_13, var_0);
    // if has_right and (b & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):       <L 179>
    var_15 = var_has_right;
    if (var_15) {
        var_17 = wp::bit_and(var_b, var_16);
        var_19 = wp::uint8(var_18);
        var_20 = (var_17 != var_19);
        var_15 = var_15 && var_20;
    }
    if (var_15) {
        var_22 = is_breakable_0(var_j, var_21, var_breakable_row);
        var_15 = var_15 && var_22;
    }
    if (var_15) {
        // if wp.abs(strain_right) >= threshold:                                              <L 180>
        var_23 = wp::abs(var_strain_right);
        var_24 = (var_23 >= var_threshold);
        if (var_24) {
            // nb = nb & KEEP_ALL_BUT_RIGHT                                                   <L 181>
            var_26 = wp::bit_and(var_14, var_25);
            // record_event(r, j, i, 1, 1, t, events)                                         <L 182>
            record_event_0(var_r, var_j, var_i, var_27, var_28, var_t, var_events);
        }
        var_29 = wp::where(var_24, var_26, var_14);
    }
    var_30 = wp::where(var_15, var_29, var_14);
    // return nb                                                                              <L 183>
    return var_30;
}


// /work/main/warpcrack/breaking.py:207
static bool is_detached_0(
    wp::int32 var_i,
    wp::int32 var_tip,
    wp::int32 var_reach)
{
    //---------
    // primal vars
    bool var_0;
    wp::int32 var_1;
    bool var_2;
    wp::int32 var_3;
    bool var_4;
    //---------
    // forward
    // def is_detached(i: int, tip: int, reach: int) -> bool:                                 <L 208>
    // return i > tip + reach or i < tip - reach                                              <L 213>
    var_1 = wp::add(var_tip, var_reach);
    var_2 = (var_i > var_1);
    var_0 = var_2;
    if (!var_0) {
        var_3 = wp::sub(var_tip, var_reach);
        var_4 = (var_i < var_3);
        var_0 = var_0 || var_4;
    }
    return var_0;
}


// /work/main/warpcrack/breaking.py:186
static bool ends_the_run_0(
    wp::uint8 var_b,
    wp::uint8 var_nb,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::int32 var_crack_row,
    wp::int32 var_stop_column)
{
    //---------
    // primal vars
    bool var_0;
    const wp::uint8 var_1 = 1;
    wp::uint8 var_2;
    const wp::int32 var_3 = 0;
    wp::uint8 var_4;
    bool var_5;
    wp::uint8 var_6;
    const wp::int32 var_7 = 0;
    wp::uint8 var_8;
    bool var_9;
    bool var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    bool var_13;
    //---------
    // forward
    // def ends_the_run(b: wp.uint8, nb: wp.uint8, j: int, i: int, crack_row: int, stop_column: int) -> bool:       <L 187>
    // return (b & BOND_UP) != wp.uint8(0) and (nb & BOND_UP) == wp.uint8(0) and j == crack_row and i + 1 >= stop_column       <L 189>
    var_2 = wp::bit_and(var_b, var_1);
    var_4 = wp::uint8(var_3);
    var_5 = (var_2 != var_4);
    var_0 = var_5;
    if (var_0) {
        var_6 = wp::bit_and(var_nb, var_1);
        var_8 = wp::uint8(var_7);
        var_9 = (var_6 == var_8);
        var_0 = var_0 && var_9;
    }
    if (var_0) {
        var_10 = (var_j == var_crack_row);
        var_0 = var_0 && var_10;
    }
    if (var_0) {
        var_12 = wp::add(var_i, var_11);
        var_13 = (var_12 >= var_stop_column);
        var_0 = var_0 && var_13;
    }
    return var_0;
}


// /work/main/warpcrack/breaking.py:192
static wp::int32 stop_code_0(
    wp::uint8 var_b,
    wp::uint8 var_nb,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::int32 var_crack_row,
    wp::int32 var_stop_column,
    wp::int32 var_tip,
    wp::int32 var_reach)
{
    //---------
    // primal vars
    bool var_0;
    const wp::int32 var_1 = 0;
    bool var_2;
    const wp::int32 var_3 = 4;
    bool var_4;
    const wp::int32 var_5 = 1;
    const wp::int32 var_6 = 0;
    //---------
    // forward
    // def stop_code(b: wp.uint8, nb: wp.uint8, j: int, i: int, crack_row: int, stop_column: int, tip: int,       <L 193>
    // if nb == b:                                                                            <L 198>
    var_0 = (var_nb == var_b);
    if (var_0) {
        // return 0                                                                           <L 199>
        return var_1;
    }
    // if is_detached(i, tip, reach):                                                         <L 200>
    var_2 = is_detached_0(var_i, var_tip, var_reach);
    if (var_2) {
        // return STOP_BULK_FAILURE                                                           <L 201>
        return var_3;
    }
    // if ends_the_run(b, nb, j, i, crack_row, stop_column):                                  <L 202>
    var_4 = ends_the_run_0(var_b, var_nb, var_j, var_i, var_crack_row, var_stop_column);
    if (var_4) {
        // return STOP_REACHED_EDGE                                                           <L 203>
        return var_5;
    }
    // return 0                                                                               <L 204>
    return var_6;
}


// /work/main/warpcrack/window/moves.py:18
static void break_window_springs_0(
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::float32> var_votes,
    wp::int32 var_slot,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::float64 var_t,
    DeviceBreakRule_568f7c6a var_rule,
    wp::int32 var_tip,
    EventLog_815d7147 var_events)
{
    //---------
    // primal vars
    wp::shape_t* var_0;
    const wp::int32 var_1 = 2;
    wp::int32 var_2;
    wp::shape_t var_3;
    wp::int32* var_4;
    wp::int32 var_5;
    wp::int32 var_6;
    wp::float32 var_7;
    wp::int32* var_8;
    wp::int32* var_9;
    wp::int32 var_10;
    wp::int32 var_11;
    wp::int32 var_12;
    wp::int32* var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32 var_16;
    wp::int32* var_17;
    wp::range_t var_18;
    wp::int32 var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 1;
    wp::int32 var_22;
    wp::int32* var_23;
    bool var_24;
    wp::int32 var_25;
    wp::int32 var_26;
    wp::int32 var_27;
    wp::int32 var_28;
    wp::int32* var_29;
    wp::int32* var_30;
    wp::range_t var_31;
    wp::int32 var_32;
    wp::int32 var_33;
    wp::int32 var_34;
    wp::int32* var_35;
    wp::int32 var_36;
    wp::int32 var_37;
    wp::int32 var_38;
    wp::uint8* var_39;
    wp::uint8 var_40;
    const wp::int32 var_41 = 1;
    wp::uint8 var_42;
    wp::int32 var_43;
    wp::float32* var_44;
    wp::float32 var_45;
    const wp::int32 var_46 = 1;
    wp::float32 var_47;
    const wp::int32 var_48 = 1;
    wp::int32 var_49;
    bool var_50;
    wp::int32* var_51;
    bool var_52;
    wp::int32 var_53;
    const wp::float32 var_54 = 0.0;
    wp::float32 var_55;
    const wp::float32 var_56 = 0.0;
    wp::float32 var_57;
    bool var_58;
    wp::int32 var_59;
    wp::int32* var_60;
    wp::int32 var_61;
    wp::int32 var_62;
    wp::float32* var_63;
    wp::float32* var_64;
    wp::float32 var_65;
    const wp::int32 var_66 = 1;
    wp::float32 var_67;
    wp::float32 var_68;
    wp::float32 var_69;
    bool var_70;
    wp::int32 var_71;
    wp::int32* var_72;
    wp::int32 var_73;
    wp::int32 var_74;
    wp::float32* var_75;
    wp::float32* var_76;
    wp::float32 var_77;
    const wp::int32 var_78 = 1;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::int32* var_82;
    wp::int32* var_83;
    wp::uint8 var_84;
    wp::int32 var_85;
    wp::int32 var_86;
    bool var_87;
    wp::int32* var_88;
    wp::int32 var_89;
    wp::int32* var_90;
    wp::int32* var_91;
    wp::int32* var_92;
    wp::int32 var_93;
    wp::int32 var_94;
    wp::int32 var_95;
    wp::int32 var_96;
    const wp::int32 var_97 = 0;
    bool var_98;
    wp::int32* var_99;
    const wp::int32 var_100 = 3;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::int32 var_103;
    //---------
    // forward
    // def break_window_springs(bonds: wp.array3d(dtype=wp.uint8), window_bonds: wp.array(dtype=wp.uint8),       <L 19>
    // cols = bonds.shape[2]                                                                  <L 28>
    var_0 = &(var_bonds.shape);
    var_3 = wp::load(var_0);
    var_2 = wp::extract(var_3, var_1);
    // rows = w.rows                                                                          <L 29>
    var_4 = &((var_w).rows);
    var_6 = wp::load(var_4);
    var_5 = wp::copy(var_6);
    // threshold = break_threshold(rule)                                                      <L 30>
    var_7 = break_threshold_0(var_rule);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 31>
    var_8 = &((var_w).first);
    var_9 = &((var_lanes).lane_col);
    var_11 = wp::load(var_8);
    var_12 = wp::load(var_9);
    var_10 = wp::add(var_11, var_12);
    var_13 = &((var_w).last);
    var_16 = wp::load(var_13);
    var_15 = wp::add(var_16, var_14);
    var_17 = &((var_lanes).col_lanes);
    var_19 = wp::load(var_17);
    var_18 = wp::range(var_10, var_15, var_19);
    start_for_0:;
        if (iter_cmp(var_18) == 0) goto end_for_0;
        var_20 = wp::iter_next(var_18);
        // span = int(1)                                                                      <L 32>
        var_22 = wp::int(var_21);
        // if i > w.hi:                                                                       <L 33>
        var_23 = &((var_w).hi);
        var_25 = wp::load(var_23);
        var_24 = (var_20 > var_25);
        if (var_24) {
            // span = cols - i                                                                <L 34>
            var_26 = wp::sub(var_2, var_20);
        }
        var_27 = wp::where(var_24, var_26, var_22);
        // cb = column_start(w, i)                                                            <L 35>
        var_28 = column_start_0(var_w, var_20);
        // for j in range(lanes.lane_row, rows, lanes.row_lanes):                             <L 36>
        var_29 = &((var_lanes).lane_row);
        var_30 = &((var_lanes).row_lanes);
        var_32 = wp::load(var_29);
        var_33 = wp::load(var_30);
        var_31 = wp::range(var_32, var_5, var_33);
        start_for_2:;
            if (iter_cmp(var_31) == 0) goto end_for_2;
            var_34 = wp::iter_next(var_31);
            // e = cb + j * w.sj                                                              <L 37>
            var_35 = &((var_w).sj);
            var_37 = wp::load(var_35);
            var_36 = wp::mul(var_34, var_37);
            var_38 = wp::add(var_28, var_36);
            // b = window_bonds[e]                                                            <L 38>
            var_39 = wp::address(var_window_bonds, var_38);
            var_42 = wp::load(var_39, var_window_bonds, var_41);
            var_40 = wp::copy(var_42);
            // u = scratch[base + e]                                                          <L 39>
            var_43 = wp::add(var_base, var_38);
            var_44 = wp::address(var_scratch, var_43);
            var_47 = wp::load(var_44, var_scratch, var_46);
            var_45 = wp::copy(var_47);
            // has_up = j + 1 < rows                                                          <L 40>
            var_49 = wp::add(var_34, var_48);
            var_50 = (var_49 < var_5);
            // has_right = i < w.last                                                         <L 41>
            var_51 = &((var_w).last);
            var_53 = wp::load(var_51);
            var_52 = (var_20 < var_53);
            // strain_up = wp.float32(0.0)                                                    <L 42>
            var_55 = wp::float32(var_54);
            // strain_right = wp.float32(0.0)                                                 <L 43>
            var_57 = wp::float32(var_56);
            // if has_up:                                                                     <L 44>
            var_58 = wp::copy(var_50);
            if (var_58) {
                // strain_up = spring_strain(u, scratch[base + e + w.sj], rule.inv_spacing)       <L 45>
                var_59 = wp::add(var_base, var_38);
                var_60 = &((var_w).sj);
                var_62 = wp::load(var_60);
                var_61 = wp::add(var_59, var_62);
                var_63 = wp::address(var_scratch, var_61);
                var_64 = &((var_rule).inv_spacing);
                var_67 = wp::load(var_63, var_scratch, var_66);
                var_68 = wp::load(var_64);
                var_65 = spring_strain_0(var_45, var_67, var_68);
            }
            var_69 = wp::where(var_58, var_65, var_55);
            // if has_right:                                                                  <L 46>
            var_70 = wp::copy(var_52);
            if (var_70) {
                // strain_right = spring_strain(u, scratch[base + e + w.sk], rule.inv_spacing)       <L 47>
                var_71 = wp::add(var_base, var_38);
                var_72 = &((var_w).sk);
                var_74 = wp::load(var_72);
                var_73 = wp::add(var_71, var_74);
                var_75 = wp::address(var_scratch, var_73);
                var_76 = &((var_rule).inv_spacing);
                var_79 = wp::load(var_75, var_scratch, var_78);
                var_80 = wp::load(var_76);
                var_77 = spring_strain_0(var_45, var_79, var_80);
            }
            var_81 = wp::where(var_70, var_77, var_57);
            // nb = break_bead(w.r, j, i, t, b, strain_up, strain_right, has_up, has_right, rule.breakable_row,       <L 48>
            var_82 = &((var_w).r);
            var_83 = &((var_rule).breakable_row);
            // threshold, span, events)                                                       <L 49>
            var_85 = wp::load(var_82);
            var_86 = wp::load(var_83);
            var_84 = break_bead_0(var_85, var_34, var_20, var_t, var_40, var_69, var_81, var_50, var_52, var_86, var_7, var_27, var_events);
            // if nb != b:                                                                    <L 50>
            var_87 = (var_84 != var_40);
            if (var_87) {
                // bonds[w.r, j, i] = nb                                                      <L 51>
                var_88 = &((var_w).r);
                var_89 = wp::load(var_88);
                wp::array_store(var_bonds, var_89, var_34, var_20, var_84);
                // window_bonds[e] = nb                                                       <L 52>
                wp::array_store(var_window_bonds, var_38, var_84);
                // code = stop_code(b, nb, j, i, rule.crack_row, rule.stop_column, tip, rule.reach)       <L 53>
                var_90 = &((var_rule).crack_row);
                var_91 = &((var_rule).stop_column);
                var_92 = &((var_rule).reach);
                var_94 = wp::load(var_90);
                var_95 = wp::load(var_91);
                var_96 = wp::load(var_92);
                var_93 = stop_code_0(var_40, var_84, var_34, var_20, var_94, var_95, var_tip, var_96);
                // if code != 0:                                                              <L 54>
                var_98 = (var_93 != var_97);
                if (var_98) {
                    // wp.atomic_max(votes, slot, w.r, VOTE_ENDED, wp.float32(code))          <L 55>
                    var_99 = &((var_w).r);
                    var_101 = wp::float32(var_93);
                    var_103 = wp::load(var_99);
                    var_102 = wp::atomic_max(var_votes, var_slot, var_103, var_100, var_101);
                }
            }
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
}


// /work/main/warpcrack/window/moves.py:58
static bool break_and_vote_0(
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::float32> var_votes,
    wp::int32 var_slot,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::float64 var_t,
    DeviceBreakRule_568f7c6a var_rule,
    wp::int32 var_tip,
    EventLog_815d7147 var_events,
    wp::array_t<wp::int32> var_active,
    wp::array_t<wp::int32> var_stop_reason)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = 3;
    wp::int32 var_2;
    wp::float32* var_3;
    const wp::float32 var_4 = 0.0;
    wp::float32 var_5;
    bool var_6;
    const wp::int32 var_7 = 3;
    wp::float32 var_8;
    wp::int32* var_9;
    const wp::int32 var_10 = 0;
    bool var_11;
    wp::int32 var_12;
    const wp::int32 var_13 = 0;
    wp::int32* var_14;
    wp::int32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    wp::int32* var_18;
    wp::int32* var_19;
    wp::int32 var_20;
    wp::float32* var_21;
    wp::int32 var_22;
    const wp::int32 var_23 = 3;
    wp::float32 var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    wp::int32 var_27;
    wp::int32* var_28;
    wp::int32 var_29;
    const bool var_30 = true;
    const bool var_31 = false;
    //---------
    // forward
    // def break_and_vote(bonds: wp.array3d(dtype=wp.uint8), window_bonds: wp.array(dtype=wp.uint8),       <L 59>
    // break_window_springs(bonds, window_bonds, scratch, votes, slot, base, w, lanes, t, rule, tip, events)       <L 65>
    break_window_springs_0(var_bonds, var_window_bonds, var_scratch, var_votes, var_slot, var_base, var_w, var_lanes, var_t, var_rule, var_tip, var_events);
    // block_barrier()                                                                        <L 66>
    block_barrier_0();
    // if votes[slot, w.r, VOTE_ENDED] > wp.float32(0.0):                                     <L 67>
    var_0 = &((var_w).r);
    var_2 = wp::load(var_0);
    var_3 = wp::address(var_votes, var_slot, var_2, var_1);
    var_5 = wp::float32(var_4);
    var_8 = wp::load(var_3, var_votes, var_7);
    var_6 = (var_8 > var_5);
    if (var_6) {
        // if lanes.lane == 0:                                                                <L 68>
        var_9 = &((var_lanes).lane);
        var_12 = wp::load(var_9);
        var_11 = (var_12 == var_10);
        if (var_11) {
            // active[w.r] = 0                                                                <L 69>
            var_14 = &((var_w).r);
            var_15 = wp::load(var_14);
            wp::array_store(var_active, var_15, var_13);
            // stop_reason[w.r] = wp.max(stop_reason[w.r], int(votes[slot, w.r, VOTE_ENDED]))       <L 70>
            var_16 = &((var_w).r);
            var_17 = wp::load(var_16);
            var_18 = wp::address(var_stop_reason, var_17);
            var_19 = &((var_w).r);
            var_20 = wp::load(var_19);
            var_21 = wp::address(var_votes, var_slot, var_20, var_1);
            var_24 = wp::load(var_21, var_votes, var_23);
            var_22 = wp::int(var_24);
            var_27 = wp::load(var_18, var_stop_reason, var_26);
            var_25 = wp::max(var_27, var_22);
            var_28 = &((var_w).r);
            var_29 = wp::load(var_28);
            wp::array_store(var_stop_reason, var_29, var_25);
        }
        // return True                                                                        <L 71>
        return var_30;
    }
    // return False                                                                           <L 72>
    return var_31;
}


// /work/main/warpcrack/breaking.py:269
static wp::int32 crack_tip_from_0(
    wp::array_t<wp::uint8> var_bonds,
    wp::int32 var_r,
    wp::int32 var_crack_row,
    wp::int32 var_start)
{
    //---------
    // primal vars
    wp::int32 var_0;
    bool var_1;
    wp::shape_t* var_2;
    const wp::int32 var_3 = 2;
    wp::int32 var_4;
    wp::shape_t var_5;
    bool var_6;
    wp::uint8* var_7;
    const wp::uint8 var_8 = 1;
    wp::uint8 var_9;
    const wp::int32 var_10 = 3;
    wp::uint8 var_11;
    const wp::int32 var_12 = 0;
    wp::uint8 var_13;
    bool var_14;
    const wp::int32 var_15 = 1;
    wp::int32 var_16;
    //---------
    // forward
    // def crack_tip_from(bonds: wp.array3d(dtype=wp.uint8), r: int, crack_row: int, start: int) -> int:       <L 270>
    // c = start                                                                              <L 273>
    var_0 = wp::copy(var_start);
    // while c < bonds.shape[2] and (bonds[r, crack_row, c] & BOND_UP) == wp.uint8(0):        <L 274>
    start_while_0:;
    var_2 = &(var_bonds.shape);
    var_5 = wp::load(var_2);
    var_4 = wp::extract(var_5, var_3);
    var_6 = (var_0 < var_4);
    var_1 = var_6;
    if (var_1) {
        var_7 = wp::address(var_bonds, var_r, var_crack_row, var_0);
        var_11 = wp::load(var_7, var_bonds, var_10);
        var_9 = wp::bit_and(var_11, var_8);
        var_13 = wp::uint8(var_12);
        var_14 = (var_9 == var_13);
        var_1 = var_1 && var_14;
    }
    if ((var_1) == false) goto end_while_0;
        // c += 1                                                                             <L 275>
        var_16 = wp::add(var_0, var_15);
        wp::assign(var_0, var_16);
    goto start_while_0;
    end_while_0:;
    // return c                                                                               <L 276>
    return var_0;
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


// /work/main/warpcrack/window/moves.py:75
static wp::int32 follow_tip_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float32> var_scratch,
    Wake_763ebda9 var_wake,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    Layout_fc006dd6 var_layout,
    wp::float64 var_t,
    wp::int32 var_tip,
    wp::int32 var_crack_row,
    wp::float64 var_top_offset,
    wp::float64 var_top_speed,
    wp::float64 var_t_end)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    wp::int32 var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 3;
    wp::int32 var_8;
    wp::shape_t var_9;
    wp::int32 var_10;
    bool var_11;
    wp::int32* var_12;
    wp::int32 var_13;
    wp::int32 var_14;
    const wp::int32 var_15 = 0;
    wp::int32 var_16;
    wp::int32* var_17;
    wp::int32* var_18;
    wp::int32 var_19;
    wp::int32 var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    wp::int32* var_24;
    wp::range_t var_25;
    wp::int32 var_26;
    wp::int32 var_27;
    wp::array_t<wp::float64>* var_28;
    wp::array_t<wp::float64> var_29;
    bool var_30;
    wp::int32* var_31;
    const wp::int32 var_32 = 0;
    bool var_33;
    wp::int32 var_34;
    wp::float64 var_35;
    bool var_36;
    wp::int32* var_37;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    wp::range_t var_40;
    wp::int32 var_41;
    wp::int32 var_42;
    wp::int32 var_43;
    wp::int32* var_44;
    wp::int32 var_45;
    wp::int32 var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    wp::int32 var_49;
    wp::int32* var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    bool var_53;
    wp::int32 var_54;
    wp::int32* var_55;
    const wp::int32 var_56 = 2;
    wp::int32 var_57;
    wp::int32 var_58;
    wp::int32* var_59;
    wp::int32 var_60;
    wp::int32 var_61;
    const wp::int32 var_62 = 1;
    wp::int32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    wp::int32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    wp::int32* var_69;
    wp::range_t var_70;
    wp::int32 var_71;
    wp::int32 var_72;
    wp::int32* var_73;
    wp::int32* var_74;
    wp::range_t var_75;
    wp::int32 var_76;
    wp::int32 var_77;
    wp::int32 var_78;
    const wp::int32 var_79 = 0;
    wp::int32* var_80;
    const wp::int32 var_81 = 1;
    wp::int32 var_82;
    wp::int32 var_83;
    wp::float32* var_84;
    wp::float32 var_85;
    const wp::int32 var_86 = 4;
    wp::float32 var_87;
    const wp::int32 var_88 = 0;
    wp::uint8* var_89;
    const wp::uint8 var_90 = 254;
    wp::uint8 var_91;
    const wp::int32 var_92 = 3;
    wp::uint8 var_93;
    wp::int32* var_94;
    const wp::int32 var_95 = 1;
    wp::int32 var_96;
    wp::int32 var_97;
    wp::uint8* var_98;
    const wp::uint8 var_99 = 1;
    wp::uint8 var_100;
    const wp::int32 var_101 = 3;
    wp::uint8 var_102;
    wp::uint8 var_103;
    wp::int32 var_104;
    //---------
    // forward
    // def follow_tip(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8),       <L 76>
    // r = w.r                                                                                <L 84>
    var_0 = &((var_w).r);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // rows = w.rows                                                                          <L 85>
    var_3 = &((var_w).rows);
    var_5 = wp::load(var_3);
    var_4 = wp::copy(var_5);
    // cols = state.shape[3]                                                                  <L 86>
    var_6 = &(var_state.shape);
    var_9 = wp::load(var_6);
    var_8 = wp::extract(var_9, var_7);
    // new_tip = crack_tip_from(bonds, r, crack_row, tip)                                     <L 87>
    var_10 = crack_tip_from_0(var_bonds, var_1, var_crack_row, var_tip);
    // if new_tip == tip:                                                                     <L 88>
    var_11 = (var_10 == var_tip);
    if (var_11) {
        // return tip                                                                         <L 89>
        return var_tip;
    }
    // store_window(state, scratch, base, w, lanes)                                           <L 90>
    store_window_0(var_state, var_scratch, var_base, var_w, var_lanes);
    // block_barrier()  # the front ghost is stored before it is copied ahead, the rear before it is examined       <L 91>
    block_barrier_0();
    // new_lo = wp.max(new_tip - layout.behind, 0)                                            <L 92>
    var_12 = &((var_layout).behind);
    var_14 = wp::load(var_12);
    var_13 = wp::sub(var_10, var_14);
    var_16 = wp::max(var_13, var_15);
    // for i in range(w.first + lanes.lane, new_lo - 1, lanes.lanes):  # the old rear ghost and the columns that left       <L 93>
    var_17 = &((var_w).first);
    var_18 = &((var_lanes).lane);
    var_20 = wp::load(var_17);
    var_21 = wp::load(var_18);
    var_19 = wp::add(var_20, var_21);
    var_23 = wp::sub(var_16, var_22);
    var_24 = &((var_lanes).lanes);
    var_26 = wp::load(var_24);
    var_25 = wp::range(var_19, var_23, var_26);
    start_for_1:;
        if (iter_cmp(var_25) == 0) goto end_for_1;
        var_27 = wp::iter_next(var_25);
        // wake.parked_time[r, i] = t                                                         <L 94>
        var_28 = &((var_wake).parked_time);
        var_29 = wp::load(var_28);
        wp::array_store(var_29, var_1, var_27, var_t);
        goto start_for_1;
    end_for_1:;
    // if lanes.lane == 0 and top_speed != wp.float64(0.0):  # under a fixed grip a parked column cannot break       <L 95>
    var_31 = &((var_lanes).lane);
    var_34 = wp::load(var_31);
    var_33 = (var_34 == var_32);
    var_30 = var_33;
    if (var_30) {
        var_35 = 0.0;
        var_36 = (var_top_speed != var_35);
        var_30 = var_30 && var_36;
    }
    if (var_30) {
        // for i in range(w.first, new_lo - 1):                                               <L 96>
        var_37 = &((var_w).first);
        var_39 = wp::sub(var_16, var_38);
        var_41 = wp::load(var_37);
        var_40 = wp::range(var_41, var_39);
        start_for_3:;
            if (iter_cmp(var_40) == 0) goto end_for_3;
            var_42 = wp::iter_next(var_40);
            // examine_parked_column(state, bonds, wake, r, i, t, t_end, top_offset, top_speed)       <L 97>
            examine_parked_column_0(var_state, var_bonds, var_wake, var_1, var_42, var_t, var_t_end, var_top_offset, var_top_speed);
            goto start_for_3;
        end_for_3:;
    }
    var_43 = wp::where(var_30, var_42, var_27);
    // new_hi = wp.min(new_tip + layout.ahead, cols - 1)                                      <L 98>
    var_44 = &((var_layout).ahead);
    var_46 = wp::load(var_44);
    var_45 = wp::add(var_10, var_46);
    var_48 = wp::sub(var_8, var_47);
    var_49 = wp::min(var_45, var_48);
    // if w.hi < cols - 1:                                                                    <L 99>
    var_50 = &((var_w).hi);
    var_52 = wp::sub(var_8, var_51);
    var_54 = wp::load(var_50);
    var_53 = (var_54 < var_52);
    if (var_53) {
        // for i in range(w.hi + 2 + lanes.lane_col, wp.min(new_hi + 1, cols - 1) + 1, lanes.col_lanes):       <L 100>
        var_55 = &((var_w).hi);
        var_58 = wp::load(var_55);
        var_57 = wp::add(var_58, var_56);
        var_59 = &((var_lanes).lane_col);
        var_61 = wp::load(var_59);
        var_60 = wp::add(var_57, var_61);
        var_63 = wp::add(var_49, var_62);
        var_65 = wp::sub(var_8, var_64);
        var_66 = wp::min(var_63, var_65);
        var_68 = wp::add(var_66, var_67);
        var_69 = &((var_lanes).col_lanes);
        var_71 = wp::load(var_69);
        var_70 = wp::range(var_60, var_68, var_71);
        start_for_5:;
            if (iter_cmp(var_70) == 0) goto end_for_5;
            var_72 = wp::iter_next(var_70);
            // for j in range(lanes.lane_row, rows, lanes.row_lanes):                         <L 102>
            var_73 = &((var_lanes).lane_row);
            var_74 = &((var_lanes).row_lanes);
            var_76 = wp::load(var_73);
            var_77 = wp::load(var_74);
            var_75 = wp::range(var_76, var_4, var_77);
            start_for_7:;
                if (iter_cmp(var_75) == 0) goto end_for_7;
                var_78 = wp::iter_next(var_75);
                // state[0, r, j, i] = state[0, r, j, w.hi + 1]                               <L 103>
                var_80 = &((var_w).hi);
                var_83 = wp::load(var_80);
                var_82 = wp::add(var_83, var_81);
                var_84 = wp::address(var_state, var_79, var_1, var_78, var_82);
                var_87 = wp::load(var_84, var_state, var_86);
                var_85 = wp::copy(var_87);
                wp::array_store(var_state, var_88, var_1, var_78, var_72, var_85);
                // bonds[r, j, i] = (bonds[r, j, i] & KEEP_ALL_BUT_UP) | (bonds[r, j, w.hi + 1] & BOND_UP)       <L 104>
                var_89 = wp::address(var_bonds, var_1, var_78, var_72);
                var_93 = wp::load(var_89, var_bonds, var_92);
                var_91 = wp::bit_and(var_93, var_90);
                var_94 = &((var_w).hi);
                var_97 = wp::load(var_94);
                var_96 = wp::add(var_97, var_95);
                var_98 = wp::address(var_bonds, var_1, var_78, var_96);
                var_102 = wp::load(var_98, var_bonds, var_101);
                var_100 = wp::bit_and(var_102, var_99);
                var_103 = wp::bit_or(var_91, var_100);
                wp::array_store(var_bonds, var_1, var_78, var_72, var_103);
                goto start_for_7;
            end_for_7:;
            goto start_for_5;
        end_for_5:;
    }
    var_104 = wp::where(var_53, var_72, var_43);
    // block_barrier()  # the new front is filled before any lane loads it (a fiber schedule cannot show it)       <L 105>
    block_barrier_0();
    // return new_tip                                                                         <L 106>
    return var_10;
}


// /work/main/warpcrack/window/rk4.py:62
static void column_walk_rk4_stage_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_stage,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_base,
    wp::int32 var_acc,
    wp::int32 var_rate0,
    wp::float32 var_hf,
    wp::float32 var_top,
    wp::float32 var_top_rate,
    wp::float32 var_relax_rate)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    wp::int32 var_8;
    wp::int32* var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    wp::int32 var_12;
    wp::int32 var_13;
    wp::int32* var_14;
    const wp::int32 var_15 = 1;
    wp::int32 var_16;
    wp::int32 var_17;
    wp::int32* var_18;
    wp::range_t var_19;
    wp::int32 var_20;
    wp::int32 var_21;
    bool var_22;
    wp::int32* var_23;
    bool var_24;
    wp::int32 var_25;
    wp::int32* var_26;
    bool var_27;
    wp::int32 var_28;
    wp::int32 var_29;
    bool var_30;
    wp::int32* var_31;
    bool var_32;
    wp::int32 var_33;
    bool var_34;
    wp::int32* var_35;
    bool var_36;
    wp::int32 var_37;
    const wp::float32 var_38 = 0.0;
    wp::float32 var_39;
    wp::int32 var_40;
    wp::int32 var_41;
    wp::float32* var_42;
    wp::float32 var_43;
    const wp::int32 var_44 = 1;
    wp::float32 var_45;
    wp::uint8* var_46;
    const wp::uint8 var_47 = 1;
    wp::uint8 var_48;
    const wp::int32 var_49 = 1;
    wp::uint8 var_50;
    const wp::int32 var_51 = 0;
    wp::uint8 var_52;
    bool var_53;
    const wp::int32 var_54 = 1;
    wp::int32 var_55;
    const wp::int32 var_56 = 1;
    wp::range_t var_57;
    wp::int32 var_58;
    wp::int32 var_59;
    wp::int32 var_60;
    wp::float32 var_61;
    const wp::int32 var_62 = 2;
    wp::int32 var_63;
    bool var_64;
    wp::int32 var_65;
    wp::int32 var_66;
    wp::float32* var_67;
    wp::float32 var_68;
    const wp::int32 var_69 = 1;
    wp::float32 var_70;
    wp::float32 var_71;
    wp::uint8* var_72;
    wp::uint8 var_73;
    const wp::int32 var_74 = 1;
    wp::uint8 var_75;
    wp::uint8 var_76;
    const wp::int32 var_77 = 0;
    wp::uint8 var_78;
    bool var_79;
    const wp::float32 var_80 = 0.0;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::float32 var_84;
    wp::float32 var_85;
    wp::float32 var_86;
    wp::float32 var_87;
    bool var_88;
    const wp::int32 var_89 = 0;
    bool var_90;
    const wp::float32 var_91 = 0.0;
    wp::float32 var_92;
    wp::int32 var_93;
    wp::int32 var_94;
    const wp::int32 var_95 = 1;
    wp::int32 var_96;
    wp::int32 var_97;
    wp::int32 var_98;
    const wp::int32 var_99 = 3;
    bool var_100;
    const wp::float32 var_101 = 0.0;
    wp::float32 var_102;
    wp::int32 var_103;
    wp::int32 var_104;
    const wp::int32 var_105 = 1;
    wp::int32 var_106;
    wp::int32 var_107;
    wp::int32 var_108;
    //---------
    // forward
    // def column_walk_rk4_stage(                                                             <L 63>
    // rows = w.rows                                                                          <L 88>
    var_0 = &((var_w).rows);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // sj = w.sj                                                                              <L 89>
    var_3 = &((var_w).sj);
    var_5 = wp::load(var_3);
    var_4 = wp::copy(var_5);
    // sk = w.sk                                                                              <L 90>
    var_6 = &((var_w).sk);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 91>
    var_9 = &((var_w).first);
    var_10 = &((var_lanes).lane_col);
    var_12 = wp::load(var_9);
    var_13 = wp::load(var_10);
    var_11 = wp::add(var_12, var_13);
    var_14 = &((var_w).last);
    var_17 = wp::load(var_14);
    var_16 = wp::add(var_17, var_15);
    var_18 = &((var_lanes).col_lanes);
    var_20 = wp::load(var_18);
    var_19 = wp::range(var_11, var_16, var_20);
    start_for_0:;
        if (iter_cmp(var_19) == 0) goto end_for_0;
        var_21 = wp::iter_next(var_19);
        // coupled = i >= w.lo and i <= w.hi                                                  <L 92>
        var_23 = &((var_w).lo);
        var_25 = wp::load(var_23);
        var_24 = (var_21 >= var_25);
        var_22 = var_24;
        if (var_22) {
            var_26 = &((var_w).hi);
            var_28 = wp::load(var_26);
            var_27 = (var_21 <= var_28);
            var_22 = var_22 && var_27;
        }
        // cb = column_start(w, i)                                                            <L 93>
        var_29 = column_start_0(var_w, var_21);
        // has_right = coupled and i < w.last                                                 <L 94>
        var_30 = var_22;
        if (var_30) {
            var_31 = &((var_w).last);
            var_33 = wp::load(var_31);
            var_32 = (var_21 < var_33);
            var_30 = var_30 && var_32;
        }
        // has_left = coupled and i > w.first                                                 <L 95>
        var_34 = var_22;
        if (var_34) {
            var_35 = &((var_w).first);
            var_37 = wp::load(var_35);
            var_36 = (var_21 > var_37);
            var_34 = var_34 && var_36;
        }
        // u_below = wp.float32(0.0)                                                          <L 96>
        var_39 = wp::float32(var_38);
        // u_here = scratch[src + cb + sj]                                                    <L 97>
        var_40 = wp::add(var_src, var_29);
        var_41 = wp::add(var_40, var_4);
        var_42 = wp::address(var_scratch, var_41);
        var_45 = wp::load(var_42, var_scratch, var_44);
        var_43 = wp::copy(var_45);
        // below_intact = (window_bonds[cb] & BOND_UP) != wp.uint8(0)                         <L 98>
        var_46 = wp::address(var_window_bonds, var_29);
        var_50 = wp::load(var_46, var_window_bonds, var_49);
        var_48 = wp::bit_and(var_50, var_47);
        var_52 = wp::uint8(var_51);
        var_53 = (var_48 != var_52);
        // for j in range(1, rows - 1):                                                       <L 99>
        var_55 = wp::sub(var_1, var_54);
        var_57 = wp::range(var_56, var_55);
        start_for_2:;
            if (iter_cmp(var_57) == 0) goto end_for_2;
            var_58 = wp::iter_next(var_57);
            // e = cb + j * sj                                                                <L 100>
            var_59 = wp::mul(var_58, var_4);
            var_60 = wp::add(var_29, var_59);
            // u_above = top                                                                  <L 101>
            var_61 = wp::copy(var_top);
            // if j + 2 < rows:                                                               <L 102>
            var_63 = wp::add(var_58, var_62);
            var_64 = (var_63 < var_1);
            if (var_64) {
                // u_above = scratch[src + e + sj]                                            <L 103>
                var_65 = wp::add(var_src, var_60);
                var_66 = wp::add(var_65, var_4);
                var_67 = wp::address(var_scratch, var_66);
                var_70 = wp::load(var_67, var_scratch, var_69);
                var_68 = wp::copy(var_70);
            }
            var_71 = wp::where(var_64, var_68, var_61);
            // b = window_bonds[e]                                                            <L 104>
            var_72 = wp::address(var_window_bonds, var_60);
            var_75 = wp::load(var_72, var_window_bonds, var_74);
            var_73 = wp::copy(var_75);
            // above_intact = (b & BOND_UP) != wp.uint8(0)                                    <L 105>
            var_76 = wp::bit_and(var_73, var_47);
            var_78 = wp::uint8(var_77);
            var_79 = (var_76 != var_78);
            // pull = spring_pull(wp.float32(0.0), above_intact, u_above, u_here)             <L 106>
            var_81 = wp::float32(var_80);
            var_82 = spring_pull_0(var_81, var_79, var_71, var_43);
            // pull = spring_pull(pull, below_intact, u_below, u_here)                        <L 107>
            var_83 = spring_pull_0(var_82, var_53, var_39, var_43);
            // pull = add_shear_pull(pull, scratch, window_bonds, src, e, sk, b, u_here, has_left, has_right)       <L 108>
            var_84 = add_shear_pull_0(var_83, var_scratch, var_window_bonds, var_src, var_60, var_7, var_73, var_43, var_34, var_30);
            // rk4_update(scratch, stage, e, relax_rate * pull, src, dst, base, acc, rate0, hf)       <L 109>
            var_85 = wp::mul(var_relax_rate, var_84);
            rk4_update_0(var_scratch, var_stage, var_60, var_85, var_src, var_dst, var_base, var_acc, var_rate0, var_hf);
            // u_below = u_here                                                               <L 110>
            var_86 = wp::copy(var_43);
            // u_here = u_above                                                               <L 111>
            var_87 = wp::copy(var_71);
            // below_intact = above_intact                                                    <L 112>
            var_88 = wp::copy(var_79);
            wp::assign(var_39, var_86);
            wp::assign(var_43, var_87);
            wp::assign(var_53, var_88);
            goto start_for_2;
        end_for_2:;
        // if stage == 0:  # the boundary rows move as prescribed                             <L 113>
        var_90 = (var_stage == var_89);
        if (var_90) {
            // scratch[rate0 + cb] = wp.float32(0.0)                                          <L 114>
            var_92 = wp::float32(var_91);
            var_93 = wp::add(var_rate0, var_29);
            wp::array_store(var_scratch, var_93, var_92);
            // scratch[rate0 + cb + (rows - 1) * sj] = top_rate                               <L 115>
            var_94 = wp::add(var_rate0, var_29);
            var_96 = wp::sub(var_1, var_95);
            var_97 = wp::mul(var_96, var_4);
            var_98 = wp::add(var_94, var_97);
            wp::array_store(var_scratch, var_98, var_top_rate);
        }
        // if stage == 3:                                                                     <L 116>
        var_100 = (var_stage == var_99);
        if (var_100) {
            // scratch[dst + cb] = wp.float32(0.0)                                            <L 117>
            var_102 = wp::float32(var_101);
            var_103 = wp::add(var_dst, var_29);
            wp::array_store(var_scratch, var_103, var_102);
            // scratch[dst + cb + (rows - 1) * sj] = top                                      <L 118>
            var_104 = wp::add(var_dst, var_29);
            var_106 = wp::sub(var_1, var_105);
            var_107 = wp::mul(var_106, var_4);
            var_108 = wp::add(var_104, var_107);
            wp::array_store(var_scratch, var_108, var_top);
        }
        goto start_for_0;
    end_for_0:;
}


// /work/main/warpcrack/window/layout.py:68
static void adj_lanes_of_0(
    wp::int32 var_lane,
    wp::int32 var_lanes,
    wp::int32 var_row_lanes,
    wp::int32 & adj_lane,
    wp::int32 & adj_lanes,
    wp::int32 & adj_row_lanes,
    Lanes_d80eab3a & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/layout.py:139
static void adj_clear_votes_0(
    wp::array_t<wp::float32> var_votes,
    wp::int32 var_slot,
    wp::int32 var_r,
    wp::array_t<wp::float32> & adj_votes,
    wp::int32 & adj_slot,
    wp::int32 & adj_r)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/layout.py:98
static void adj_window_at_0(
    Layout_fc006dd6 var_layout,
    wp::int32 var_r,
    wp::int32 var_tip,
    wp::int32 var_rows,
    wp::int32 var_cols,
    Layout_fc006dd6 & adj_layout,
    wp::int32 & adj_r,
    wp::int32 & adj_tip,
    wp::int32 & adj_rows,
    wp::int32 & adj_cols,
    Window_c46d9f72 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:131
static void adj_record_event_0(
    wp::int32 var_r,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::int32 var_kind,
    wp::int32 var_span,
    wp::float64 var_t,
    EventLog_815d7147 var_events,
    wp::int32 & adj_r,
    wp::int32 & adj_j,
    wp::int32 & adj_i,
    wp::int32 & adj_kind,
    wp::int32 & adj_span,
    wp::float64 & adj_t,
    EventLog_815d7147 & adj_events)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/wake.py:219
static void adj_tear_flaps_0(
    wp::array_t<wp::uint8> var_bonds,
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::float64 var_t,
    wp::float64 var_slack,
    EventLog_815d7147 var_events,
    wp::array_t<wp::uint8> & adj_bonds,
    Wake_763ebda9 & adj_wake,
    wp::int32 & adj_r,
    wp::float64 & adj_t,
    wp::float64 & adj_slack,
    EventLog_815d7147 & adj_events,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/moves.py:115
static void adj_finish_replica_0(
    wp::array_t<wp::uint8> var_bonds,
    Wake_763ebda9 var_wake,
    wp::array_t<wp::int32> var_stop_reason,
    wp::int32 var_r,
    wp::float64 var_t,
    wp::float64 var_min_step,
    EventLog_815d7147 var_events,
    wp::array_t<wp::uint8> & adj_bonds,
    Wake_763ebda9 & adj_wake,
    wp::array_t<wp::int32> & adj_stop_reason,
    wp::int32 & adj_r,
    wp::float64 & adj_t,
    wp::float64 & adj_min_step,
    EventLog_815d7147 & adj_events)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/layout.py:115
static void adj_column_start_0(
    Window_c46d9f72 var_w,
    wp::int32 var_i,
    Window_c46d9f72 & adj_w,
    wp::int32 & adj_i,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/layout.py:121
static void adj_store_window_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::array_t<wp::float32> & adj_state,
    wp::array_t<wp::float32> & adj_scratch,
    wp::int32 & adj_base,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/moves.py:141
static void adj_leave_launch_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float32> var_scratch,
    Wake_763ebda9 var_wake,
    wp::array_t<wp::int32> var_stop_reason,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    bool var_entered,
    bool var_running,
    wp::int32 var_loaded,
    wp::float64 var_t,
    wp::float64 var_min_step,
    EventLog_815d7147 var_events,
    wp::array_t<wp::float32> & adj_state,
    wp::array_t<wp::uint8> & adj_bonds,
    wp::array_t<wp::float32> & adj_scratch,
    Wake_763ebda9 & adj_wake,
    wp::array_t<wp::int32> & adj_stop_reason,
    wp::int32 & adj_base,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    bool & adj_entered,
    bool & adj_running,
    wp::int32 & adj_loaded,
    wp::float64 & adj_t,
    wp::float64 & adj_min_step,
    EventLog_815d7147 & adj_events)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/layout.py:147
static void adj_load_window_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::array_t<wp::float32> & adj_state,
    wp::array_t<wp::uint8> & adj_bonds,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::uint8> & adj_window_bonds,
    wp::int32 & adj_base,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/layout.py:18
static CUDA_CALLABLE void adj_block_barrier_0(
    )
{
}


// /work/main/warpcrack/kernels.py:33
static void adj_clamp_step_0(
    wp::float64 var_h,
    wp::float64 var_t,
    wp::float64 var_until,
    wp::float64 var_min_step,
    wp::float64 & adj_h,
    wp::float64 & adj_t,
    wp::float64 & adj_until,
    wp::float64 & adj_min_step,
    wp::float64 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/kernels.py:358
static void adj_capped_step_0(
    wp::float64 var_h,
    wp::float64 var_t,
    wp::float64 var_last_advance,
    wp::float64 var_interval,
    wp::float64 var_steps_per_advance,
    wp::float64 var_shortest_step,
    wp::float64 & adj_h,
    wp::float64 & adj_t,
    wp::float64 & adj_last_advance,
    wp::float64 & adj_interval,
    wp::float64 & adj_steps_per_advance,
    wp::float64 & adj_shortest_step,
    wp::float64 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/kernels.py:28
static void adj_top_displacement_0(
    wp::float64 var_top_offset,
    wp::float64 var_top_speed,
    wp::float64 var_t,
    wp::float64 & adj_top_offset,
    wp::float64 & adj_top_speed,
    wp::float64 & adj_t,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:103
static void adj_spring_pull_0(
    wp::float32 var_pull,
    bool var_intact,
    wp::float32 var_u_other,
    wp::float32 var_u_here,
    wp::float32 & adj_pull,
    bool & adj_intact,
    wp::float32 & adj_u_other,
    wp::float32 & adj_u_here,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/rk4.py:48
static void adj_add_shear_pull_0(
    wp::float32 var_pull,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::int32 var_src,
    wp::int32 var_e,
    wp::int32 var_sk,
    wp::uint8 var_b,
    wp::float32 var_u_here,
    bool var_has_left,
    bool var_has_right,
    wp::float32 & adj_pull,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::uint8> & adj_window_bonds,
    wp::int32 & adj_src,
    wp::int32 & adj_e,
    wp::int32 & adj_sk,
    wp::uint8 & adj_b,
    wp::float32 & adj_u_here,
    bool & adj_has_left,
    bool & adj_has_right,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/rk4.py:25
static void adj_rk4_update_0(
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_stage,
    wp::int32 var_e,
    wp::float32 var_f,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_base,
    wp::int32 var_acc,
    wp::int32 var_rate0,
    wp::float32 var_hf,
    wp::array_t<wp::float32> & adj_scratch,
    wp::int32 & adj_stage,
    wp::int32 & adj_e,
    wp::float32 & adj_f,
    wp::int32 & adj_src,
    wp::int32 & adj_dst,
    wp::int32 & adj_base,
    wp::int32 & adj_acc,
    wp::int32 & adj_rate0,
    wp::float32 & adj_hf)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/rk4.py:121
static void adj_bead_rk4_stage_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_stage,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_base,
    wp::int32 var_acc,
    wp::int32 var_rate0,
    wp::float32 var_hf,
    wp::float32 var_top,
    wp::float32 var_top_rate,
    wp::float32 var_relax_rate,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::uint8> & adj_window_bonds,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::int32 & adj_stage,
    wp::int32 & adj_src,
    wp::int32 & adj_dst,
    wp::int32 & adj_base,
    wp::int32 & adj_acc,
    wp::int32 & adj_rate0,
    wp::float32 & adj_hf,
    wp::float32 & adj_top,
    wp::float32 & adj_top_rate,
    wp::float32 & adj_relax_rate)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:89
static void adj_break_threshold_0(
    DeviceBreakRule_568f7c6a var_rule,
    DeviceBreakRule_568f7c6a & adj_rule,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:216
static void adj_is_breakable_0(
    wp::int32 var_j,
    wp::int32 var_is_vertical,
    wp::int32 var_breakable_row,
    wp::int32 & adj_j,
    wp::int32 & adj_is_vertical,
    wp::int32 & adj_breakable_row,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:95
static void adj_spring_strain_0(
    wp::float32 var_u_low,
    wp::float32 var_u_high,
    wp::float32 var_inv_spacing,
    wp::float32 & adj_u_low,
    wp::float32 & adj_u_high,
    wp::float32 & adj_inv_spacing,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:244
static void adj_quadratic_crossing_0(
    wp::float32 var_e0,
    wp::float32 var_de0,
    wp::float32 var_e1,
    wp::float32 var_target,
    wp::float32 & adj_e0,
    wp::float32 & adj_de0,
    wp::float32 & adj_e1,
    wp::float32 & adj_target,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/rk4.py:172
static void adj_window_crossings_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_trial,
    wp::int32 var_base,
    wp::int32 var_rate0,
    wp::float32 var_hf,
    DeviceBreakRule_568f7c6a var_rule,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::uint8> & adj_window_bonds,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::int32 & adj_trial,
    wp::int32 & adj_base,
    wp::int32 & adj_rate0,
    wp::float32 & adj_hf,
    DeviceBreakRule_568f7c6a & adj_rule,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/moves.py:109
static void adj_flaps_tear_now_0(
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::float64 var_t,
    wp::float64 var_min_step,
    Wake_763ebda9 & adj_wake,
    wp::int32 & adj_r,
    wp::float64 & adj_t,
    wp::float64 & adj_min_step,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/moves.py:123
static void adj_accept_time_0(
    wp::array_t<wp::float64> var_time,
    wp::array_t<wp::float64> var_stop_time,
    wp::array_t<wp::int32> var_stop_reason,
    wp::array_t<wp::int32> var_active,
    Wake_763ebda9 var_wake,
    wp::int32 var_r,
    wp::int32 var_lane,
    wp::float64 var_t,
    wp::float64 var_min_step,
    wp::array_t<wp::float64> & adj_time,
    wp::array_t<wp::float64> & adj_stop_time,
    wp::array_t<wp::int32> & adj_stop_reason,
    wp::array_t<wp::int32> & adj_active,
    Wake_763ebda9 & adj_wake,
    wp::int32 & adj_r,
    wp::int32 & adj_lane,
    wp::float64 & adj_t,
    wp::float64 & adj_min_step,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:152
static void adj_break_bead_0(
    wp::int32 var_r,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::float64 var_t,
    wp::uint8 var_b,
    wp::float32 var_strain_up,
    wp::float32 var_strain_right,
    bool var_has_up,
    bool var_has_right,
    wp::int32 var_breakable_row,
    wp::float32 var_threshold,
    wp::int32 var_span,
    EventLog_815d7147 var_events,
    wp::int32 & adj_r,
    wp::int32 & adj_j,
    wp::int32 & adj_i,
    wp::float64 & adj_t,
    wp::uint8 & adj_b,
    wp::float32 & adj_strain_up,
    wp::float32 & adj_strain_right,
    bool & adj_has_up,
    bool & adj_has_right,
    wp::int32 & adj_breakable_row,
    wp::float32 & adj_threshold,
    wp::int32 & adj_span,
    EventLog_815d7147 & adj_events,
    wp::uint8 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:207
static void adj_is_detached_0(
    wp::int32 var_i,
    wp::int32 var_tip,
    wp::int32 var_reach,
    wp::int32 & adj_i,
    wp::int32 & adj_tip,
    wp::int32 & adj_reach,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:186
static void adj_ends_the_run_0(
    wp::uint8 var_b,
    wp::uint8 var_nb,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::int32 var_crack_row,
    wp::int32 var_stop_column,
    wp::uint8 & adj_b,
    wp::uint8 & adj_nb,
    wp::int32 & adj_j,
    wp::int32 & adj_i,
    wp::int32 & adj_crack_row,
    wp::int32 & adj_stop_column,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:192
static void adj_stop_code_0(
    wp::uint8 var_b,
    wp::uint8 var_nb,
    wp::int32 var_j,
    wp::int32 var_i,
    wp::int32 var_crack_row,
    wp::int32 var_stop_column,
    wp::int32 var_tip,
    wp::int32 var_reach,
    wp::uint8 & adj_b,
    wp::uint8 & adj_nb,
    wp::int32 & adj_j,
    wp::int32 & adj_i,
    wp::int32 & adj_crack_row,
    wp::int32 & adj_stop_column,
    wp::int32 & adj_tip,
    wp::int32 & adj_reach,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/moves.py:18
static void adj_break_window_springs_0(
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::float32> var_votes,
    wp::int32 var_slot,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::float64 var_t,
    DeviceBreakRule_568f7c6a var_rule,
    wp::int32 var_tip,
    EventLog_815d7147 var_events,
    wp::array_t<wp::uint8> & adj_bonds,
    wp::array_t<wp::uint8> & adj_window_bonds,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::float32> & adj_votes,
    wp::int32 & adj_slot,
    wp::int32 & adj_base,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::float64 & adj_t,
    DeviceBreakRule_568f7c6a & adj_rule,
    wp::int32 & adj_tip,
    EventLog_815d7147 & adj_events)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/moves.py:58
static void adj_break_and_vote_0(
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::float32> var_votes,
    wp::int32 var_slot,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::float64 var_t,
    DeviceBreakRule_568f7c6a var_rule,
    wp::int32 var_tip,
    EventLog_815d7147 var_events,
    wp::array_t<wp::int32> var_active,
    wp::array_t<wp::int32> var_stop_reason,
    wp::array_t<wp::uint8> & adj_bonds,
    wp::array_t<wp::uint8> & adj_window_bonds,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::float32> & adj_votes,
    wp::int32 & adj_slot,
    wp::int32 & adj_base,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::float64 & adj_t,
    DeviceBreakRule_568f7c6a & adj_rule,
    wp::int32 & adj_tip,
    EventLog_815d7147 & adj_events,
    wp::array_t<wp::int32> & adj_active,
    wp::array_t<wp::int32> & adj_stop_reason,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/breaking.py:269
static void adj_crack_tip_from_0(
    wp::array_t<wp::uint8> var_bonds,
    wp::int32 var_r,
    wp::int32 var_crack_row,
    wp::int32 var_start,
    wp::array_t<wp::uint8> & adj_bonds,
    wp::int32 & adj_r,
    wp::int32 & adj_crack_row,
    wp::int32 & adj_start,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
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


// /work/main/warpcrack/window/moves.py:75
static void adj_follow_tip_0(
    wp::array_t<wp::float32> var_state,
    wp::array_t<wp::uint8> var_bonds,
    wp::array_t<wp::float32> var_scratch,
    Wake_763ebda9 var_wake,
    wp::int32 var_base,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    Layout_fc006dd6 var_layout,
    wp::float64 var_t,
    wp::int32 var_tip,
    wp::int32 var_crack_row,
    wp::float64 var_top_offset,
    wp::float64 var_top_speed,
    wp::float64 var_t_end,
    wp::array_t<wp::float32> & adj_state,
    wp::array_t<wp::uint8> & adj_bonds,
    wp::array_t<wp::float32> & adj_scratch,
    Wake_763ebda9 & adj_wake,
    wp::int32 & adj_base,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    Layout_fc006dd6 & adj_layout,
    wp::float64 & adj_t,
    wp::int32 & adj_tip,
    wp::int32 & adj_crack_row,
    wp::float64 & adj_top_offset,
    wp::float64 & adj_top_speed,
    wp::float64 & adj_t_end,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/rk4.py:62
static void adj_column_walk_rk4_stage_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_stage,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_base,
    wp::int32 var_acc,
    wp::int32 var_rate0,
    wp::float32 var_hf,
    wp::float32 var_top,
    wp::float32 var_top_rate,
    wp::float32 var_relax_rate,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::uint8> & adj_window_bonds,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::int32 & adj_stage,
    wp::int32 & adj_src,
    wp::int32 & adj_dst,
    wp::int32 & adj_base,
    wp::int32 & adj_acc,
    wp::int32 & adj_rate0,
    wp::float32 & adj_hf,
    wp::float32 & adj_top,
    wp::float32 & adj_top_rate,
    wp::float32 & adj_relax_rate)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__window_iterations_kernel__locals__multi_window_iterations_3ccaf3be {
    wp::array_t<wp::float32> state;
    wp::array_t<wp::uint8> bonds;
    wp::array_t<wp::int32> active;
    wp::array_t<wp::float64> time;
    wp::array_t<wp::float64> step;
    wp::array_t<wp::float64> top_offset;
    wp::array_t<wp::float64> top_speed;
    wp::array_t<wp::float64> stop_time;
    wp::array_t<wp::float64> landing_time;
    wp::array_t<wp::int32> blowup;
    wp::array_t<wp::int32> window_tip;
    wp::array_t<wp::int32> stop_reason;
    Wake_763ebda9 wake;
    wp::array_t<wp::float64> advance;
    WindowBuffers_c86d0f8b buffers;
    Layout_fc006dd6 layout;
    wp::int32 iterations;
    wp::float32 relax_rate;
    wp::float64 nominal_step;
    wp::float64 min_step;
    wp::float64 steps_per_advance;
    DeviceBreakRule_568f7c6a rule;
    EventLog_815d7147 events;
};


template <bool wp_linear_contiguous>
static void _window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__window_iterations_kernel__locals__multi_window_iterations_3ccaf3be *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_state = _wp_args->state;
    wp::array_t<wp::uint8> var_bonds = _wp_args->bonds;
    wp::array_t<wp::int32> var_active = _wp_args->active;
    wp::array_t<wp::float64> var_time = _wp_args->time;
    wp::array_t<wp::float64> var_step = _wp_args->step;
    wp::array_t<wp::float64> var_top_offset = _wp_args->top_offset;
    wp::array_t<wp::float64> var_top_speed = _wp_args->top_speed;
    wp::array_t<wp::float64> var_stop_time = _wp_args->stop_time;
    wp::array_t<wp::float64> var_landing_time = _wp_args->landing_time;
    wp::array_t<wp::int32> var_blowup = _wp_args->blowup;
    wp::array_t<wp::int32> var_window_tip = _wp_args->window_tip;
    wp::array_t<wp::int32> var_stop_reason = _wp_args->stop_reason;
    Wake_763ebda9 var_wake = _wp_args->wake;
    wp::array_t<wp::float64> var_advance = _wp_args->advance;
    WindowBuffers_c86d0f8b var_buffers = _wp_args->buffers;
    Layout_fc006dd6 var_layout = _wp_args->layout;
    wp::int32 var_iterations = _wp_args->iterations;
    wp::float32 var_relax_rate = _wp_args->relax_rate;
    wp::float64 var_nominal_step = _wp_args->nominal_step;
    wp::float64 var_min_step = _wp_args->min_step;
    wp::float64 var_steps_per_advance = _wp_args->steps_per_advance;
    DeviceBreakRule_568f7c6a var_rule = _wp_args->rule;
    EventLog_815d7147 var_events = _wp_args->events;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    Lanes_d80eab3a var_4;
    wp::int32 var_5;
    wp::array_t<wp::float32>* var_6;
    wp::array_t<wp::float32> var_7;
    wp::array_t<wp::float32> var_8;
    wp::array_t<wp::uint8>* var_9;
    wp::array_t<wp::uint8> var_10;
    wp::array_t<wp::uint8> var_11;
    wp::array_t<wp::float32>* var_12;
    wp::array_t<wp::float32> var_13;
    wp::array_t<wp::float32> var_14;
    wp::shape_t* var_15;
    const wp::int32 var_16 = 2;
    wp::int32 var_17;
    wp::shape_t var_18;
    wp::shape_t* var_19;
    const wp::int32 var_20 = 3;
    wp::int32 var_21;
    wp::shape_t var_22;
    wp::int32* var_23;
    wp::int32 var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 2;
    wp::int32 var_27;
    const wp::int32 var_28 = 3;
    wp::int32 var_29;
    const wp::int32 var_30 = 4;
    wp::int32 var_31;
    const wp::int32 var_32 = 5;
    wp::int32 var_33;
    wp::int32* var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 1;
    wp::int32 var_37;
    wp::int32* var_38;
    const wp::int32 var_39 = 0;
    bool var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    bool var_43;
    wp::float64* var_44;
    wp::float64 var_45;
    const wp::int32 var_46 = 1;
    wp::float64 var_47;
    wp::float64* var_48;
    wp::float64 var_49;
    const wp::int32 var_50 = 1;
    wp::float64 var_51;
    const wp::int32 var_52 = 0;
    wp::float64* var_53;
    wp::float64 var_54;
    const wp::int32 var_55 = 2;
    wp::float64 var_56;
    const wp::int32 var_57 = 1;
    wp::float64* var_58;
    wp::float64 var_59;
    const wp::int32 var_60 = 2;
    wp::float64 var_61;
    const wp::int32 var_62 = 0;
    bool var_63;
    const wp::int32 var_64 = 0;
    const wp::int32 var_65 = 0;
    wp::int32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    Window_c46d9f72 var_69;
    wp::range_t var_70;
    wp::int32 var_71;
    const wp::int32 var_72 = 2;
    wp::int32 var_73;
    Window_c46d9f72 var_74;
    wp::int32 var_75;
    bool var_76;
    const wp::int32 var_77 = 1;
    bool var_78;
    const wp::int32 var_79 = 0;
    wp::int32 var_80;
    const wp::int32 var_81 = 1;
    wp::int32 var_82;
    wp::int32 var_83;
    wp::array_t<wp::float64>* var_84;
    wp::array_t<wp::float64> var_85;
    wp::float64* var_86;
    wp::float64 var_87;
    const wp::int32 var_88 = 1;
    wp::float64 var_89;
    const wp::float32 var_90 = 0.015625;
    wp::float64 var_91;
    wp::float64 var_92;
    wp::float64 var_93;
    wp::float32 var_94;
    wp::float64* var_95;
    wp::float32 var_96;
    const wp::int32 var_97 = 1;
    wp::float64 var_98;
    const wp::int32 var_99 = 0;
    wp::float64* var_100;
    wp::float64* var_101;
    const wp::vec_t<4, wp::float32> var_102 = wp::initializer_array<4,wp::float32>{0.0, 0.5, 0.5, 1.0};
    wp::float32 var_103;
    wp::float64 var_104;
    wp::float64 var_105;
    wp::float64 var_106;
    wp::float32 var_107;
    const wp::int32 var_108 = 1;
    wp::float64 var_109;
    const wp::int32 var_110 = 1;
    wp::float64 var_111;
    wp::int32 var_112;
    wp::int32 var_113;
    const wp::int32 var_114 = 0;
    bool var_115;
    wp::int32 var_116;
    const wp::int32 var_117 = 1;
    bool var_118;
    wp::int32 var_119;
    const wp::int32 var_120 = 2;
    bool var_121;
    wp::int32 var_122;
    wp::int32 var_123;
    wp::int32 var_124;
    wp::int32 var_125;
    wp::int32 var_126;
    wp::int32 var_127;
    wp::int32 var_128;
    wp::int32 var_129;
    const bool var_130 = false;
    bool var_131;
    const wp::int32 var_132 = 0;
    bool var_133;
    const wp::int32 var_134 = 0;
    bool var_135;
    const wp::int32 var_136 = 1;
    wp::int32 var_137;
    const wp::int32 var_138 = 1;
    wp::float64* var_139;
    wp::float64* var_140;
    wp::float32 var_141;
    wp::float64 var_142;
    wp::float64 var_143;
    wp::float64 var_144;
    wp::float32 var_145;
    const wp::int32 var_146 = 1;
    wp::float64 var_147;
    const wp::int32 var_148 = 1;
    wp::float64 var_149;
    wp::int32 var_150;
    wp::int32 var_151;
    const wp::int32 var_152 = 0;
    bool var_153;
    wp::int32 var_154;
    const wp::int32 var_155 = 1;
    bool var_156;
    wp::int32 var_157;
    const wp::int32 var_158 = 2;
    bool var_159;
    wp::int32 var_160;
    wp::int32 var_161;
    wp::int32 var_162;
    wp::int32 var_163;
    wp::int32 var_164;
    wp::int32 var_165;
    wp::int32 var_166;
    wp::int32 var_167;
    const bool var_168 = false;
    bool var_169;
    const wp::int32 var_170 = 0;
    bool var_171;
    const wp::int32 var_172 = 0;
    bool var_173;
    const wp::int32 var_174 = 1;
    wp::int32 var_175;
    const wp::int32 var_176 = 2;
    wp::float64* var_177;
    wp::float64* var_178;
    wp::float32 var_179;
    wp::float64 var_180;
    wp::float64 var_181;
    wp::float64 var_182;
    wp::float32 var_183;
    const wp::int32 var_184 = 1;
    wp::float64 var_185;
    const wp::int32 var_186 = 1;
    wp::float64 var_187;
    wp::int32 var_188;
    wp::int32 var_189;
    const wp::int32 var_190 = 0;
    bool var_191;
    wp::int32 var_192;
    const wp::int32 var_193 = 1;
    bool var_194;
    wp::int32 var_195;
    const wp::int32 var_196 = 2;
    bool var_197;
    wp::int32 var_198;
    wp::int32 var_199;
    wp::int32 var_200;
    wp::int32 var_201;
    wp::int32 var_202;
    wp::int32 var_203;
    wp::int32 var_204;
    wp::int32 var_205;
    const bool var_206 = false;
    bool var_207;
    const wp::int32 var_208 = 0;
    bool var_209;
    const wp::int32 var_210 = 0;
    bool var_211;
    const wp::int32 var_212 = 1;
    wp::int32 var_213;
    const wp::int32 var_214 = 3;
    wp::float64* var_215;
    wp::float64* var_216;
    wp::float32 var_217;
    wp::float64 var_218;
    wp::float64 var_219;
    wp::float64 var_220;
    wp::float32 var_221;
    const wp::int32 var_222 = 1;
    wp::float64 var_223;
    const wp::int32 var_224 = 1;
    wp::float64 var_225;
    wp::int32 var_226;
    wp::int32 var_227;
    const wp::int32 var_228 = 0;
    bool var_229;
    wp::int32 var_230;
    const wp::int32 var_231 = 1;
    bool var_232;
    wp::int32 var_233;
    const wp::int32 var_234 = 2;
    bool var_235;
    wp::int32 var_236;
    wp::int32 var_237;
    wp::int32 var_238;
    wp::int32 var_239;
    wp::int32 var_240;
    wp::int32 var_241;
    wp::int32 var_242;
    wp::int32 var_243;
    const bool var_244 = false;
    bool var_245;
    const wp::int32 var_246 = 0;
    bool var_247;
    const wp::int32 var_248 = 0;
    bool var_249;
    const wp::int32 var_250 = 1;
    wp::int32 var_251;
    wp::vec_t<3, wp::float32> var_252;
    const wp::int32 var_253 = 0;
    wp::float32 var_254;
    const wp::float32 var_255 = 2.0;
    wp::float32 var_256;
    bool var_257;
    const wp::int32 var_258 = 0;
    const wp::int32 var_259 = 0;
    wp::float32 var_260;
    wp::float32 var_261;
    const wp::int32 var_262 = 1;
    wp::float32 var_263;
    const wp::float32 var_264 = 0.0;
    wp::float32 var_265;
    bool var_266;
    const wp::int32 var_267 = 1;
    const wp::int32 var_268 = 1;
    wp::float32 var_269;
    wp::float32 var_270;
    const wp::int32 var_271 = 2;
    wp::float32 var_272;
    const wp::float32 var_273 = 0.0;
    wp::float32 var_274;
    bool var_275;
    const wp::int32 var_276 = 2;
    const wp::int32 var_277 = 2;
    wp::float32 var_278;
    wp::float32 var_279;
    wp::float32* var_280;
    wp::float32 var_281;
    const wp::int32 var_282 = 3;
    wp::float32 var_283;
    wp::float32* var_284;
    const wp::float32 var_285 = 0.0;
    wp::float32 var_286;
    bool var_287;
    const wp::int32 var_288 = 3;
    wp::float32 var_289;
    const wp::int32 var_290 = 0;
    bool var_291;
    const wp::int32 var_292 = 1;
    const wp::int32 var_293 = 0;
    bool var_294;
    const wp::float32 var_295 = 1.0;
    wp::float32 var_296;
    bool var_297;
    bool var_298;
    wp::float64 var_299;
    wp::float64 var_300;
    wp::float64 var_301;
    const wp::int32 var_302 = 0;
    bool var_303;
    wp::float64 var_304;
    wp::int32 var_305;
    Window_c46d9f72 var_306;
    const wp::int32 var_307 = 1;
    wp::int32 var_308;
    wp::int32 var_309;
    wp::float64 var_310;
    wp::float64* var_311;
    wp::float64 var_312;
    const wp::int32 var_313 = 1;
    wp::float64 var_314;
    wp::float64* var_315;
    wp::float64 var_316;
    const wp::int32 var_317 = 1;
    wp::float64 var_318;
    const wp::int32 var_319 = 0;
    bool var_320;
    bool var_321;
    wp::float32* var_322;
    const wp::float32 var_323 = 0.0;
    wp::float32 var_324;
    bool var_325;
    const wp::int32 var_326 = 3;
    wp::float32 var_327;
    bool var_328;
    wp::float64 var_329;
    wp::float64 var_330;
    wp::int32 var_331;
    wp::int32 var_332;
    Window_c46d9f72 var_333;
    bool var_334;
    const bool var_335 = false;
    bool var_336;
    wp::int32* var_337;
    wp::float64* var_338;
    wp::float64* var_339;
    wp::float64* var_340;
    wp::int32 var_341;
    wp::int32 var_342;
    const wp::int32 var_343 = 1;
    wp::float64 var_344;
    const wp::int32 var_345 = 1;
    wp::float64 var_346;
    const wp::int32 var_347 = 1;
    wp::float64 var_348;
    bool var_349;
    wp::float64 var_350;
    wp::float64 var_351;
    wp::int32 var_352;
    const wp::int32 var_353 = 1;
    const wp::int32 var_354 = 0;
    bool var_355;
    const wp::int32 var_356 = 0;
    const wp::int32 var_357 = 1;
    wp::int32 var_358;
    wp::float64 var_359;
    wp::float64 var_360;
    wp::int32 var_361;
    wp::int32 var_362;
    //---------
    // forward
    // def multi_window_iterations(                                                           <L 236>
    // r, lane = wp.tid()                                                                     <L 289>
    builtin_tid2d(var_0, var_1);
    // lanes = lanes_of(lane, wp.block_dim(), layout.row_lanes)                               <L 290>
    var_2 = builtin_block_dim();
    var_3 = &((var_layout).row_lanes);
    var_5 = wp::load(var_3);
    var_4 = lanes_of_0(var_1, var_2, var_5);
    // scratch = buffers.scratch                                                              <L 291>
    var_6 = &((var_buffers).scratch);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // window_bonds = buffers.window_bonds                                                    <L 292>
    var_9 = &((var_buffers).window_bonds);
    var_11 = wp::load(var_9);
    var_10 = wp::copy(var_11);
    // votes = buffers.votes                                                                  <L 293>
    var_12 = &((var_buffers).votes);
    var_14 = wp::load(var_12);
    var_13 = wp::copy(var_14);
    // rows = state.shape[2]                                                                  <L 294>
    var_15 = &(var_state.shape);
    var_18 = wp::load(var_15);
    var_17 = wp::extract(var_18, var_16);
    // cols = state.shape[3]                                                                  <L 295>
    var_19 = &(var_state.shape);
    var_22 = wp::load(var_19);
    var_21 = wp::extract(var_22, var_20);
    // section = layout.section                                                               <L 296>
    var_23 = &((var_layout).section);
    var_25 = wp::load(var_23);
    var_24 = wp::copy(var_25);
    // stage_a = 2 * section                                                                  <L 297>
    var_27 = wp::mul(var_26, var_24);
    // stage_b = 3 * section                                                                  <L 298>
    var_29 = wp::mul(var_28, var_24);
    // acc = 4 * section                                                                      <L 299>
    var_31 = wp::mul(var_30, var_24);
    // rate0 = 5 * section                                                                    <L 300>
    var_33 = wp::mul(var_32, var_24);
    // tip = window_tip[r]                                                                    <L 301>
    var_34 = wp::address(var_window_tip, var_0);
    var_37 = wp::load(var_34, var_window_tip, var_36);
    var_35 = wp::copy(var_37);
    // running = active[r] != 0                                                               <L 302>
    var_38 = wp::address(var_active, var_0);
    var_42 = wp::load(var_38, var_active, var_41);
    var_40 = (var_42 != var_39);
    // entered = running  # a replica that stops in this launch finishes here (its parked flaps)       <L 303>
    var_43 = wp::copy(var_40);
    // t = time[r]                                                                            <L 304>
    var_44 = wp::address(var_time, var_0);
    var_47 = wp::load(var_44, var_time, var_46);
    var_45 = wp::copy(var_47);
    // h = step[r]                                                                            <L 305>
    var_48 = wp::address(var_step, var_0);
    var_51 = wp::load(var_48, var_step, var_50);
    var_49 = wp::copy(var_51);
    // last_advance = advance[r, 0]                                                           <L 306>
    var_53 = wp::address(var_advance, var_0, var_52);
    var_56 = wp::load(var_53, var_advance, var_55);
    var_54 = wp::copy(var_56);
    // interval = advance[r, 1]                                                               <L 307>
    var_58 = wp::address(var_advance, var_0, var_57);
    var_61 = wp::load(var_58, var_advance, var_60);
    var_59 = wp::copy(var_61);
    // if lane == 0:  # lane 0 writes the scalars only after the first iteration's load barrier       <L 308>
    var_63 = (var_1 == var_62);
    if (var_63) {
        // clear_votes(votes, 0, r)                                                           <L 309>
        clear_votes_0(var_13, var_64, var_0);
    }
    // held = int(0)  # which of sections 0 and 1 holds the accepted window                   <L 310>
    var_66 = wp::int(var_65);
    // loaded = int(1)  # 1: the window must be (re)loaded from the lattice state             <L 311>
    var_68 = wp::int(var_67);
    // w = window_at(layout, r, tip, rows, cols)  # the window of the current iteration       <L 312>
    var_69 = window_at_0(var_layout, var_0, var_35, var_17, var_21);
    // for it in range(iterations):                                                           <L 313>
    var_70 = wp::range(var_iterations);
    start_for_0:;
        if (iter_cmp(var_70) == 0) goto end_for_0;
        var_71 = wp::iter_next(var_70);
        // slot = it % 2                                                                      <L 314>
        var_73 = wp::mod(var_71, var_72);
        // w = window_at(layout, r, tip, rows, cols)                                          <L 315>
        var_74 = window_at_0(var_layout, var_0, var_35, var_17, var_21);
        // base = held * section                                                              <L 316>
        var_75 = wp::mul(var_66, var_24);
        // if not running:                                                                    <L 317>
        var_76 = wp::unot(var_40);
        if (var_76) {
            // leave_launch(state, bonds, scratch, wake, stop_reason, base, w, lanes, entered, running, loaded, t,       <L 318>
            // min_step, events)                                                              <L 319>
            leave_launch_0(var_state, var_bonds, var_7, var_wake, var_stop_reason, var_75, var_74, var_4, var_43, var_40, var_68, var_45, var_min_step, var_events);
            // return                                                                         <L 320>
            return;
        }
        // if loaded == 1:                                                                    <L 321>
        var_78 = (var_68 == var_77);
        if (var_78) {
            // load_window(state, bonds, scratch, window_bonds, base, w, lanes)               <L 322>
            load_window_0(var_state, var_bonds, var_7, var_10, var_75, var_74, var_4);
            // loaded = 0                                                                     <L 323>
            // block_barrier()                                                                <L 324>
            block_barrier_0();
        }
        var_80 = wp::where(var_78, var_79, var_68);
        // trial = (1 - held) * section                                                       <L 325>
        var_82 = wp::sub(var_81, var_66);
        var_83 = wp::mul(var_82, var_24);
        // h = clamp_step(h, t, wake.failure[r], min_step)                                    <L 326>
        var_84 = &((var_wake).failure);
        var_85 = wp::load(var_84);
        var_86 = wp::address(var_85, var_0);
        var_89 = wp::load(var_86, var_85, var_88);
        var_87 = clamp_step_0(var_49, var_45, var_89, var_min_step);
        // h = capped_step(h, t, last_advance, interval, steps_per_advance,                   <L 327>
        // nominal_step * wp.float64(FIRST_STEP_FRACTION))                                    <L 328>
        var_91 = 0.015625;
        var_92 = wp::mul(var_nominal_step, var_91);
        var_93 = capped_step_0(var_87, var_45, var_54, var_59, var_steps_per_advance, var_92);
        // hf = wp.float32(h)                                                                 <L 329>
        var_94 = wp::float32(var_93);
        // top_rate = wp.float32(top_speed[r])                                                <L 330>
        var_95 = wp::address(var_top_speed, var_0);
        var_98 = wp::load(var_95, var_top_speed, var_97);
        var_96 = wp::float32(var_98);
        // for stage in range(4):                                                             <L 331>
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_100 = wp::address(var_top_offset, var_0);
        var_101 = wp::address(var_top_speed, var_0);
        var_103 = wp::extract(var_102, var_99);
        var_104 = wp::float64(var_103);
        var_105 = wp::mul(var_104, var_93);
        var_106 = wp::add(var_45, var_105);
        var_109 = wp::load(var_100, var_top_offset, var_108);
        var_111 = wp::load(var_101, var_top_speed, var_110);
        var_107 = top_displacement_0(var_109, var_111, var_106);
        // src = stage_a                                                                      <L 333>
        var_112 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_113 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_115 = (var_99 == var_114);
        if (var_115) {
            // src = base                                                                     <L 336>
            var_116 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_118 = (var_99 == var_117);
            if (var_118) {
                // dst = stage_b                                                              <L 338>
                var_119 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_121 = (var_99 == var_120);
                if (var_121) {
                    // src = stage_b                                                          <L 340>
                    var_122 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_123 = wp::copy(var_83);
                }
                var_124 = wp::where(var_121, var_122, var_112);
                var_125 = wp::where(var_121, var_113, var_123);
            }
            var_126 = wp::where(var_118, var_112, var_124);
            var_127 = wp::where(var_118, var_119, var_125);
        }
        var_128 = wp::where(var_115, var_116, var_126);
        var_129 = wp::where(var_115, var_113, var_127);
        // if wp.static(column_walk):                                                         <L 343>
        // bead_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 347>
        // top_rate, relax_rate)                                                              <L 348>
        bead_rk4_stage_0(var_7, var_10, var_74, var_4, var_99, var_128, var_129, var_75, var_31, var_33, var_94, var_107, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_133 = (var_99 == var_132);
        var_131 = var_133;
        if (var_131) {
            var_135 = (var_1 == var_134);
            var_131 = var_131 && var_135;
        }
        if (var_131) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_137 = wp::sub(var_136, var_73);
            clear_votes_0(var_13, var_137, var_0);
        }
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_139 = wp::address(var_top_offset, var_0);
        var_140 = wp::address(var_top_speed, var_0);
        var_141 = wp::extract(var_102, var_138);
        var_142 = wp::float64(var_141);
        var_143 = wp::mul(var_142, var_93);
        var_144 = wp::add(var_45, var_143);
        var_147 = wp::load(var_139, var_top_offset, var_146);
        var_149 = wp::load(var_140, var_top_speed, var_148);
        var_145 = top_displacement_0(var_147, var_149, var_144);
        // src = stage_a                                                                      <L 333>
        var_150 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_151 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_153 = (var_138 == var_152);
        if (var_153) {
            // src = base                                                                     <L 336>
            var_154 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_156 = (var_138 == var_155);
            if (var_156) {
                // dst = stage_b                                                              <L 338>
                var_157 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_159 = (var_138 == var_158);
                if (var_159) {
                    // src = stage_b                                                          <L 340>
                    var_160 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_161 = wp::copy(var_83);
                }
                var_162 = wp::where(var_159, var_160, var_150);
                var_163 = wp::where(var_159, var_151, var_161);
            }
            var_164 = wp::where(var_156, var_150, var_162);
            var_165 = wp::where(var_156, var_157, var_163);
        }
        var_166 = wp::where(var_153, var_154, var_164);
        var_167 = wp::where(var_153, var_151, var_165);
        // if wp.static(column_walk):                                                         <L 343>
        // bead_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 347>
        // top_rate, relax_rate)                                                              <L 348>
        bead_rk4_stage_0(var_7, var_10, var_74, var_4, var_138, var_166, var_167, var_75, var_31, var_33, var_94, var_145, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_171 = (var_138 == var_170);
        var_169 = var_171;
        if (var_169) {
            var_173 = (var_1 == var_172);
            var_169 = var_169 && var_173;
        }
        if (var_169) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_175 = wp::sub(var_174, var_73);
            clear_votes_0(var_13, var_175, var_0);
        }
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_177 = wp::address(var_top_offset, var_0);
        var_178 = wp::address(var_top_speed, var_0);
        var_179 = wp::extract(var_102, var_176);
        var_180 = wp::float64(var_179);
        var_181 = wp::mul(var_180, var_93);
        var_182 = wp::add(var_45, var_181);
        var_185 = wp::load(var_177, var_top_offset, var_184);
        var_187 = wp::load(var_178, var_top_speed, var_186);
        var_183 = top_displacement_0(var_185, var_187, var_182);
        // src = stage_a                                                                      <L 333>
        var_188 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_189 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_191 = (var_176 == var_190);
        if (var_191) {
            // src = base                                                                     <L 336>
            var_192 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_194 = (var_176 == var_193);
            if (var_194) {
                // dst = stage_b                                                              <L 338>
                var_195 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_197 = (var_176 == var_196);
                if (var_197) {
                    // src = stage_b                                                          <L 340>
                    var_198 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_199 = wp::copy(var_83);
                }
                var_200 = wp::where(var_197, var_198, var_188);
                var_201 = wp::where(var_197, var_189, var_199);
            }
            var_202 = wp::where(var_194, var_188, var_200);
            var_203 = wp::where(var_194, var_195, var_201);
        }
        var_204 = wp::where(var_191, var_192, var_202);
        var_205 = wp::where(var_191, var_189, var_203);
        // if wp.static(column_walk):                                                         <L 343>
        // bead_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 347>
        // top_rate, relax_rate)                                                              <L 348>
        bead_rk4_stage_0(var_7, var_10, var_74, var_4, var_176, var_204, var_205, var_75, var_31, var_33, var_94, var_183, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_209 = (var_176 == var_208);
        var_207 = var_209;
        if (var_207) {
            var_211 = (var_1 == var_210);
            var_207 = var_207 && var_211;
        }
        if (var_207) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_213 = wp::sub(var_212, var_73);
            clear_votes_0(var_13, var_213, var_0);
        }
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_215 = wp::address(var_top_offset, var_0);
        var_216 = wp::address(var_top_speed, var_0);
        var_217 = wp::extract(var_102, var_214);
        var_218 = wp::float64(var_217);
        var_219 = wp::mul(var_218, var_93);
        var_220 = wp::add(var_45, var_219);
        var_223 = wp::load(var_215, var_top_offset, var_222);
        var_225 = wp::load(var_216, var_top_speed, var_224);
        var_221 = top_displacement_0(var_223, var_225, var_220);
        // src = stage_a                                                                      <L 333>
        var_226 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_227 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_229 = (var_214 == var_228);
        if (var_229) {
            // src = base                                                                     <L 336>
            var_230 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_232 = (var_214 == var_231);
            if (var_232) {
                // dst = stage_b                                                              <L 338>
                var_233 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_235 = (var_214 == var_234);
                if (var_235) {
                    // src = stage_b                                                          <L 340>
                    var_236 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_237 = wp::copy(var_83);
                }
                var_238 = wp::where(var_235, var_236, var_226);
                var_239 = wp::where(var_235, var_227, var_237);
            }
            var_240 = wp::where(var_232, var_226, var_238);
            var_241 = wp::where(var_232, var_233, var_239);
        }
        var_242 = wp::where(var_229, var_230, var_240);
        var_243 = wp::where(var_229, var_227, var_241);
        // if wp.static(column_walk):                                                         <L 343>
        // bead_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 347>
        // top_rate, relax_rate)                                                              <L 348>
        bead_rk4_stage_0(var_7, var_10, var_74, var_4, var_214, var_242, var_243, var_75, var_31, var_33, var_94, var_221, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_247 = (var_214 == var_246);
        var_245 = var_247;
        if (var_245) {
            var_249 = (var_1 == var_248);
            var_245 = var_245 && var_249;
        }
        if (var_245) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_251 = wp::sub(var_250, var_73);
            clear_votes_0(var_13, var_251, var_0);
        }
        // mine = window_crossings(scratch, window_bonds, w, lanes, trial, base, rate0, hf, rule)       <L 352>
        var_252 = window_crossings_0(var_7, var_10, var_74, var_4, var_83, var_75, var_33, var_94, var_rule);
        // if mine[0] < wp.float32(2.0):                                                      <L 353>
        var_254 = wp::extract(var_252, var_253);
        var_256 = wp::float32(var_255);
        var_257 = (var_254 < var_256);
        if (var_257) {
            // wp.atomic_min(votes, slot, r, VOTE_CROSSING, mine[0])                          <L 354>
            var_260 = wp::extract(var_252, var_259);
            var_261 = wp::atomic_min(var_13, var_73, var_0, var_258, var_260);
        }
        // if mine[1] > wp.float32(0.0):                                                      <L 355>
        var_263 = wp::extract(var_252, var_262);
        var_265 = wp::float32(var_264);
        var_266 = (var_263 > var_265);
        if (var_266) {
            // wp.atomic_max(votes, slot, r, VOTE_AT_CRITICAL, mine[1])                       <L 356>
            var_269 = wp::extract(var_252, var_268);
            var_270 = wp::atomic_max(var_13, var_73, var_0, var_267, var_269);
        }
        // if mine[2] > wp.float32(0.0):                                                      <L 357>
        var_272 = wp::extract(var_252, var_271);
        var_274 = wp::float32(var_273);
        var_275 = (var_272 > var_274);
        if (var_275) {
            // wp.atomic_max(votes, slot, r, VOTE_UNSTABLE, mine[2])                          <L 358>
            var_278 = wp::extract(var_252, var_277);
            var_279 = wp::atomic_max(var_13, var_73, var_0, var_276, var_278);
        }
        // block_barrier()                                                                    <L 359>
        block_barrier_0();
        // crossing = votes[slot, r, VOTE_CROSSING]                                           <L 360>
        var_280 = wp::address(var_13, var_73, var_0, var_258);
        var_283 = wp::load(var_280, var_13, var_282);
        var_281 = wp::copy(var_283);
        // if votes[slot, r, VOTE_UNSTABLE] > wp.float32(0.0):                                <L 361>
        var_284 = wp::address(var_13, var_73, var_0, var_276);
        var_286 = wp::float32(var_285);
        var_289 = wp::load(var_284, var_13, var_288);
        var_287 = (var_289 > var_286);
        if (var_287) {
            // if lane == 0:                                                                  <L 362>
            var_291 = (var_1 == var_290);
            if (var_291) {
                // blowup[r] = 1                                                              <L 363>
                wp::array_store(var_blowup, var_0, var_292);
                // active[r] = 0                                                              <L 364>
                wp::array_store(var_active, var_0, var_293);
            }
            // store_window(state, scratch, base, w, lanes)                                   <L 365>
            store_window_0(var_state, var_7, var_75, var_74, var_4);
            // return                                                                         <L 366>
            return;
        }
        // if crossing < wp.float32(1.0) and h > min_step:                                    <L 367>
        var_296 = wp::float32(var_295);
        var_297 = (var_281 < var_296);
        var_294 = var_297;
        if (var_294) {
            var_298 = (var_93 > var_min_step);
            var_294 = var_294 && var_298;
        }
        if (var_294) {
            // h = wp.max(h * wp.float64(crossing), min_step)                                 <L 368>
            var_299 = wp::float64(var_281);
            var_300 = wp::mul(var_93, var_299);
            var_301 = wp::max(var_300, var_min_step);
            // if lane == 0:                                                                  <L 369>
            var_303 = (var_1 == var_302);
            if (var_303) {
                // step[r] = h                                                                <L 370>
                wp::array_store(var_step, var_0, var_301);
            }
            // continue                                                                       <L 371>
            wp::assign(var_49, var_301);
            wp::assign(var_68, var_80);
            wp::assign(var_69, var_74);
            goto start_for_0;
        }
        var_304 = wp::where(var_294, var_49, var_93);
        var_305 = wp::where(var_294, var_68, var_80);
        var_306 = wp::where(var_294, var_69, var_74);
        // held = 1 - held                                                                    <L 373>
        var_308 = wp::sub(var_307, var_66);
        // base = trial                                                                       <L 374>
        var_309 = wp::copy(var_83);
        // t = t + h                                                                          <L 375>
        var_310 = wp::add(var_45, var_304);
        // h = clamp_step(clamp_step(nominal_step, t, landing_time[r], min_step), t, stop_time[r], min_step)       <L 376>
        var_311 = wp::address(var_landing_time, var_0);
        var_314 = wp::load(var_311, var_landing_time, var_313);
        var_312 = clamp_step_0(var_nominal_step, var_310, var_314, var_min_step);
        var_315 = wp::address(var_stop_time, var_0);
        var_318 = wp::load(var_315, var_stop_time, var_317);
        var_316 = clamp_step_0(var_312, var_310, var_318, var_min_step);
        // if lane == 0:                                                                      <L 377>
        var_320 = (var_1 == var_319);
        if (var_320) {
            // step[r] = h                                                                    <L 378>
            wp::array_store(var_step, var_0, var_316);
        }
        // running = accept_time(time, stop_time, stop_reason, active, wake, r, lane, t, min_step)       <L 379>
        var_321 = accept_time_0(var_time, var_stop_time, var_stop_reason, var_active, var_wake, var_0, var_1, var_310, var_min_step);
        // if votes[slot, r, VOTE_AT_CRITICAL] == wp.float32(0.0):                            <L 380>
        var_322 = wp::address(var_13, var_73, var_0, var_267);
        var_324 = wp::float32(var_323);
        var_327 = wp::load(var_322, var_13, var_326);
        var_325 = (var_327 == var_324);
        if (var_325) {
            // continue                                                                       <L 381>
            wp::assign(var_40, var_321);
            wp::assign(var_45, var_310);
            wp::assign(var_49, var_316);
            wp::assign(var_66, var_308);
            wp::assign(var_68, var_305);
            wp::assign(var_69, var_306);
            goto start_for_0;
        }
        var_328 = wp::where(var_325, var_40, var_321);
        var_329 = wp::where(var_325, var_45, var_310);
        var_330 = wp::where(var_325, var_49, var_316);
        var_331 = wp::where(var_325, var_66, var_308);
        var_332 = wp::where(var_325, var_68, var_305);
        var_333 = wp::where(var_325, var_69, var_306);
        // if break_and_vote(bonds, window_bonds, scratch, votes, slot, base, w, lanes, t, rule, tip, events,       <L 382>
        // active, stop_reason):                                                              <L 383>
        var_334 = break_and_vote_0(var_bonds, var_10, var_7, var_13, var_73, var_309, var_333, var_4, var_329, var_rule, var_35, var_events, var_active, var_stop_reason);
        if (var_334) {
            // running = False                                                                <L 384>
        }
        var_336 = wp::where(var_334, var_335, var_328);
        // new_tip = follow_tip(state, bonds, scratch, wake, base, w, lanes, layout, t, tip, rule.crack_row,       <L 386>
        var_337 = &((var_rule).crack_row);
        // top_offset[r], top_speed[r], stop_time[r])                                         <L 387>
        var_338 = wp::address(var_top_offset, var_0);
        var_339 = wp::address(var_top_speed, var_0);
        var_340 = wp::address(var_stop_time, var_0);
        var_342 = wp::load(var_337);
        var_344 = wp::load(var_338, var_top_offset, var_343);
        var_346 = wp::load(var_339, var_top_speed, var_345);
        var_348 = wp::load(var_340, var_stop_time, var_347);
        var_341 = follow_tip_0(var_state, var_bonds, var_7, var_wake, var_309, var_333, var_4, var_layout, var_329, var_35, var_342, var_344, var_346, var_348);
        // if new_tip != tip:                                                                 <L 388>
        var_349 = (var_341 != var_35);
        if (var_349) {
            // interval = t - last_advance                                                    <L 389>
            var_350 = wp::sub(var_329, var_54);
            // last_advance = t                                                               <L 390>
            var_351 = wp::copy(var_329);
            // tip = new_tip                                                                  <L 391>
            var_352 = wp::copy(var_341);
            // loaded = 1                                                                     <L 392>
            // if lane == 0:                                                                  <L 393>
            var_355 = (var_1 == var_354);
            if (var_355) {
                // window_tip[r] = tip                                                        <L 394>
                wp::array_store(var_window_tip, var_0, var_352);
                // advance[r, 0] = last_advance                                               <L 395>
                wp::array_store(var_advance, var_0, var_356, var_351);
                // advance[r, 1] = interval                                                   <L 396>
                wp::array_store(var_advance, var_0, var_357, var_350);
            }
        }
        var_358 = wp::where(var_349, var_352, var_35);
        var_359 = wp::where(var_349, var_351, var_54);
        var_360 = wp::where(var_349, var_350, var_59);
        var_361 = wp::where(var_349, var_353, var_332);
        wp::assign(var_35, var_358);
        wp::assign(var_40, var_336);
        wp::assign(var_45, var_329);
        wp::assign(var_49, var_330);
        wp::assign(var_54, var_359);
        wp::assign(var_59, var_360);
        wp::assign(var_66, var_331);
        wp::assign(var_68, var_361);
        wp::assign(var_69, var_333);
        goto start_for_0;
    end_for_0:;
    // leave_launch(state, bonds, scratch, wake, stop_reason, held * section, w, lanes, entered, running, loaded, t,       <L 398>
    var_362 = wp::mul(var_66, var_24);
    // min_step, events)                                                                      <L 399>
    leave_launch_0(var_state, var_bonds, var_7, var_wake, var_stop_reason, var_362, var_69, var_4, var_43, var_40, var_68, var_45, var_min_step, var_events);
}



struct _window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_block_payload_forward
{
    wp_args__window_iterations_kernel__locals__multi_window_iterations_3ccaf3be* args;
    wp::tile_shared_storage_t* tile_mem;
    size_t block_first;
};

static void _window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_block_thunk_forward(
    void* dim_ptr, size_t, int lane, void* payload_ptr)
{
    wp::launch_bounds_t<2>* dim = (wp::launch_bounds_t<2>*)dim_ptr;
    _window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_block_payload_forward* payload = (_window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_block_payload_forward*)payload_ptr;
    wp::tile_shared_storage_t::bind(payload->tile_mem);
    const size_t task_index = payload->block_first + (size_t)lane;
    _window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_kernel_forward<false>(*dim, task_index, payload->args);
}

extern "C" {

// Python CPU entry points
WP_API void _window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__window_iterations_kernel__locals__multi_window_iterations_3ccaf3be *_wp_args)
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
        _window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_block_payload_forward payload = { _wp_args, &tile_mem, block_first };
        if (!wp_cpu_run_block(
                WP_TILE_BLOCK_DIM, active_count, &_window_iterations_kernel__locals__multi_window_iterations_3ccaf3be_cpu_block_thunk_forward, dim, block_id, &payload))
            return;
        block_first += (size_t)active_count;
        ++block_id;
    }
}

} // extern C

struct wp_args__window_iterations_kernel__locals__multi_window_iterations_bd524022 {
    wp::array_t<wp::float32> state;
    wp::array_t<wp::uint8> bonds;
    wp::array_t<wp::int32> active;
    wp::array_t<wp::float64> time;
    wp::array_t<wp::float64> step;
    wp::array_t<wp::float64> top_offset;
    wp::array_t<wp::float64> top_speed;
    wp::array_t<wp::float64> stop_time;
    wp::array_t<wp::float64> landing_time;
    wp::array_t<wp::int32> blowup;
    wp::array_t<wp::int32> window_tip;
    wp::array_t<wp::int32> stop_reason;
    Wake_763ebda9 wake;
    wp::array_t<wp::float64> advance;
    WindowBuffers_c86d0f8b buffers;
    Layout_fc006dd6 layout;
    wp::int32 iterations;
    wp::float32 relax_rate;
    wp::float64 nominal_step;
    wp::float64 min_step;
    wp::float64 steps_per_advance;
    DeviceBreakRule_568f7c6a rule;
    EventLog_815d7147 events;
};


template <bool wp_linear_contiguous>
static void _window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__window_iterations_kernel__locals__multi_window_iterations_bd524022 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_state = _wp_args->state;
    wp::array_t<wp::uint8> var_bonds = _wp_args->bonds;
    wp::array_t<wp::int32> var_active = _wp_args->active;
    wp::array_t<wp::float64> var_time = _wp_args->time;
    wp::array_t<wp::float64> var_step = _wp_args->step;
    wp::array_t<wp::float64> var_top_offset = _wp_args->top_offset;
    wp::array_t<wp::float64> var_top_speed = _wp_args->top_speed;
    wp::array_t<wp::float64> var_stop_time = _wp_args->stop_time;
    wp::array_t<wp::float64> var_landing_time = _wp_args->landing_time;
    wp::array_t<wp::int32> var_blowup = _wp_args->blowup;
    wp::array_t<wp::int32> var_window_tip = _wp_args->window_tip;
    wp::array_t<wp::int32> var_stop_reason = _wp_args->stop_reason;
    Wake_763ebda9 var_wake = _wp_args->wake;
    wp::array_t<wp::float64> var_advance = _wp_args->advance;
    WindowBuffers_c86d0f8b var_buffers = _wp_args->buffers;
    Layout_fc006dd6 var_layout = _wp_args->layout;
    wp::int32 var_iterations = _wp_args->iterations;
    wp::float32 var_relax_rate = _wp_args->relax_rate;
    wp::float64 var_nominal_step = _wp_args->nominal_step;
    wp::float64 var_min_step = _wp_args->min_step;
    wp::float64 var_steps_per_advance = _wp_args->steps_per_advance;
    DeviceBreakRule_568f7c6a var_rule = _wp_args->rule;
    EventLog_815d7147 var_events = _wp_args->events;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    Lanes_d80eab3a var_4;
    wp::int32 var_5;
    wp::array_t<wp::float32>* var_6;
    wp::array_t<wp::float32> var_7;
    wp::array_t<wp::float32> var_8;
    wp::array_t<wp::uint8>* var_9;
    wp::array_t<wp::uint8> var_10;
    wp::array_t<wp::uint8> var_11;
    wp::array_t<wp::float32>* var_12;
    wp::array_t<wp::float32> var_13;
    wp::array_t<wp::float32> var_14;
    wp::shape_t* var_15;
    const wp::int32 var_16 = 2;
    wp::int32 var_17;
    wp::shape_t var_18;
    wp::shape_t* var_19;
    const wp::int32 var_20 = 3;
    wp::int32 var_21;
    wp::shape_t var_22;
    wp::int32* var_23;
    wp::int32 var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 2;
    wp::int32 var_27;
    const wp::int32 var_28 = 3;
    wp::int32 var_29;
    const wp::int32 var_30 = 4;
    wp::int32 var_31;
    const wp::int32 var_32 = 5;
    wp::int32 var_33;
    wp::int32* var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 1;
    wp::int32 var_37;
    wp::int32* var_38;
    const wp::int32 var_39 = 0;
    bool var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    bool var_43;
    wp::float64* var_44;
    wp::float64 var_45;
    const wp::int32 var_46 = 1;
    wp::float64 var_47;
    wp::float64* var_48;
    wp::float64 var_49;
    const wp::int32 var_50 = 1;
    wp::float64 var_51;
    const wp::int32 var_52 = 0;
    wp::float64* var_53;
    wp::float64 var_54;
    const wp::int32 var_55 = 2;
    wp::float64 var_56;
    const wp::int32 var_57 = 1;
    wp::float64* var_58;
    wp::float64 var_59;
    const wp::int32 var_60 = 2;
    wp::float64 var_61;
    const wp::int32 var_62 = 0;
    bool var_63;
    const wp::int32 var_64 = 0;
    const wp::int32 var_65 = 0;
    wp::int32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    Window_c46d9f72 var_69;
    wp::range_t var_70;
    wp::int32 var_71;
    const wp::int32 var_72 = 2;
    wp::int32 var_73;
    Window_c46d9f72 var_74;
    wp::int32 var_75;
    bool var_76;
    const wp::int32 var_77 = 1;
    bool var_78;
    const wp::int32 var_79 = 0;
    wp::int32 var_80;
    const wp::int32 var_81 = 1;
    wp::int32 var_82;
    wp::int32 var_83;
    wp::array_t<wp::float64>* var_84;
    wp::array_t<wp::float64> var_85;
    wp::float64* var_86;
    wp::float64 var_87;
    const wp::int32 var_88 = 1;
    wp::float64 var_89;
    const wp::float32 var_90 = 0.015625;
    wp::float64 var_91;
    wp::float64 var_92;
    wp::float64 var_93;
    wp::float32 var_94;
    wp::float64* var_95;
    wp::float32 var_96;
    const wp::int32 var_97 = 1;
    wp::float64 var_98;
    const wp::int32 var_99 = 0;
    wp::float64* var_100;
    wp::float64* var_101;
    const wp::vec_t<4, wp::float32> var_102 = wp::initializer_array<4,wp::float32>{0.0, 0.5, 0.5, 1.0};
    wp::float32 var_103;
    wp::float64 var_104;
    wp::float64 var_105;
    wp::float64 var_106;
    wp::float32 var_107;
    const wp::int32 var_108 = 1;
    wp::float64 var_109;
    const wp::int32 var_110 = 1;
    wp::float64 var_111;
    wp::int32 var_112;
    wp::int32 var_113;
    const wp::int32 var_114 = 0;
    bool var_115;
    wp::int32 var_116;
    const wp::int32 var_117 = 1;
    bool var_118;
    wp::int32 var_119;
    const wp::int32 var_120 = 2;
    bool var_121;
    wp::int32 var_122;
    wp::int32 var_123;
    wp::int32 var_124;
    wp::int32 var_125;
    wp::int32 var_126;
    wp::int32 var_127;
    wp::int32 var_128;
    wp::int32 var_129;
    const bool var_130 = true;
    bool var_131;
    const wp::int32 var_132 = 0;
    bool var_133;
    const wp::int32 var_134 = 0;
    bool var_135;
    const wp::int32 var_136 = 1;
    wp::int32 var_137;
    const wp::int32 var_138 = 1;
    wp::float64* var_139;
    wp::float64* var_140;
    wp::float32 var_141;
    wp::float64 var_142;
    wp::float64 var_143;
    wp::float64 var_144;
    wp::float32 var_145;
    const wp::int32 var_146 = 1;
    wp::float64 var_147;
    const wp::int32 var_148 = 1;
    wp::float64 var_149;
    wp::int32 var_150;
    wp::int32 var_151;
    const wp::int32 var_152 = 0;
    bool var_153;
    wp::int32 var_154;
    const wp::int32 var_155 = 1;
    bool var_156;
    wp::int32 var_157;
    const wp::int32 var_158 = 2;
    bool var_159;
    wp::int32 var_160;
    wp::int32 var_161;
    wp::int32 var_162;
    wp::int32 var_163;
    wp::int32 var_164;
    wp::int32 var_165;
    wp::int32 var_166;
    wp::int32 var_167;
    const bool var_168 = true;
    bool var_169;
    const wp::int32 var_170 = 0;
    bool var_171;
    const wp::int32 var_172 = 0;
    bool var_173;
    const wp::int32 var_174 = 1;
    wp::int32 var_175;
    const wp::int32 var_176 = 2;
    wp::float64* var_177;
    wp::float64* var_178;
    wp::float32 var_179;
    wp::float64 var_180;
    wp::float64 var_181;
    wp::float64 var_182;
    wp::float32 var_183;
    const wp::int32 var_184 = 1;
    wp::float64 var_185;
    const wp::int32 var_186 = 1;
    wp::float64 var_187;
    wp::int32 var_188;
    wp::int32 var_189;
    const wp::int32 var_190 = 0;
    bool var_191;
    wp::int32 var_192;
    const wp::int32 var_193 = 1;
    bool var_194;
    wp::int32 var_195;
    const wp::int32 var_196 = 2;
    bool var_197;
    wp::int32 var_198;
    wp::int32 var_199;
    wp::int32 var_200;
    wp::int32 var_201;
    wp::int32 var_202;
    wp::int32 var_203;
    wp::int32 var_204;
    wp::int32 var_205;
    const bool var_206 = true;
    bool var_207;
    const wp::int32 var_208 = 0;
    bool var_209;
    const wp::int32 var_210 = 0;
    bool var_211;
    const wp::int32 var_212 = 1;
    wp::int32 var_213;
    const wp::int32 var_214 = 3;
    wp::float64* var_215;
    wp::float64* var_216;
    wp::float32 var_217;
    wp::float64 var_218;
    wp::float64 var_219;
    wp::float64 var_220;
    wp::float32 var_221;
    const wp::int32 var_222 = 1;
    wp::float64 var_223;
    const wp::int32 var_224 = 1;
    wp::float64 var_225;
    wp::int32 var_226;
    wp::int32 var_227;
    const wp::int32 var_228 = 0;
    bool var_229;
    wp::int32 var_230;
    const wp::int32 var_231 = 1;
    bool var_232;
    wp::int32 var_233;
    const wp::int32 var_234 = 2;
    bool var_235;
    wp::int32 var_236;
    wp::int32 var_237;
    wp::int32 var_238;
    wp::int32 var_239;
    wp::int32 var_240;
    wp::int32 var_241;
    wp::int32 var_242;
    wp::int32 var_243;
    const bool var_244 = true;
    bool var_245;
    const wp::int32 var_246 = 0;
    bool var_247;
    const wp::int32 var_248 = 0;
    bool var_249;
    const wp::int32 var_250 = 1;
    wp::int32 var_251;
    wp::vec_t<3, wp::float32> var_252;
    const wp::int32 var_253 = 0;
    wp::float32 var_254;
    const wp::float32 var_255 = 2.0;
    wp::float32 var_256;
    bool var_257;
    const wp::int32 var_258 = 0;
    const wp::int32 var_259 = 0;
    wp::float32 var_260;
    wp::float32 var_261;
    const wp::int32 var_262 = 1;
    wp::float32 var_263;
    const wp::float32 var_264 = 0.0;
    wp::float32 var_265;
    bool var_266;
    const wp::int32 var_267 = 1;
    const wp::int32 var_268 = 1;
    wp::float32 var_269;
    wp::float32 var_270;
    const wp::int32 var_271 = 2;
    wp::float32 var_272;
    const wp::float32 var_273 = 0.0;
    wp::float32 var_274;
    bool var_275;
    const wp::int32 var_276 = 2;
    const wp::int32 var_277 = 2;
    wp::float32 var_278;
    wp::float32 var_279;
    wp::float32* var_280;
    wp::float32 var_281;
    const wp::int32 var_282 = 3;
    wp::float32 var_283;
    wp::float32* var_284;
    const wp::float32 var_285 = 0.0;
    wp::float32 var_286;
    bool var_287;
    const wp::int32 var_288 = 3;
    wp::float32 var_289;
    const wp::int32 var_290 = 0;
    bool var_291;
    const wp::int32 var_292 = 1;
    const wp::int32 var_293 = 0;
    bool var_294;
    const wp::float32 var_295 = 1.0;
    wp::float32 var_296;
    bool var_297;
    bool var_298;
    wp::float64 var_299;
    wp::float64 var_300;
    wp::float64 var_301;
    const wp::int32 var_302 = 0;
    bool var_303;
    wp::float64 var_304;
    wp::int32 var_305;
    Window_c46d9f72 var_306;
    const wp::int32 var_307 = 1;
    wp::int32 var_308;
    wp::int32 var_309;
    wp::float64 var_310;
    wp::float64* var_311;
    wp::float64 var_312;
    const wp::int32 var_313 = 1;
    wp::float64 var_314;
    wp::float64* var_315;
    wp::float64 var_316;
    const wp::int32 var_317 = 1;
    wp::float64 var_318;
    const wp::int32 var_319 = 0;
    bool var_320;
    bool var_321;
    wp::float32* var_322;
    const wp::float32 var_323 = 0.0;
    wp::float32 var_324;
    bool var_325;
    const wp::int32 var_326 = 3;
    wp::float32 var_327;
    bool var_328;
    wp::float64 var_329;
    wp::float64 var_330;
    wp::int32 var_331;
    wp::int32 var_332;
    Window_c46d9f72 var_333;
    bool var_334;
    const bool var_335 = false;
    bool var_336;
    wp::int32* var_337;
    wp::float64* var_338;
    wp::float64* var_339;
    wp::float64* var_340;
    wp::int32 var_341;
    wp::int32 var_342;
    const wp::int32 var_343 = 1;
    wp::float64 var_344;
    const wp::int32 var_345 = 1;
    wp::float64 var_346;
    const wp::int32 var_347 = 1;
    wp::float64 var_348;
    bool var_349;
    wp::float64 var_350;
    wp::float64 var_351;
    wp::int32 var_352;
    const wp::int32 var_353 = 1;
    const wp::int32 var_354 = 0;
    bool var_355;
    const wp::int32 var_356 = 0;
    const wp::int32 var_357 = 1;
    wp::int32 var_358;
    wp::float64 var_359;
    wp::float64 var_360;
    wp::int32 var_361;
    wp::int32 var_362;
    //---------
    // forward
    // def multi_window_iterations(                                                           <L 236>
    // r, lane = wp.tid()                                                                     <L 289>
    builtin_tid2d(var_0, var_1);
    // lanes = lanes_of(lane, wp.block_dim(), layout.row_lanes)                               <L 290>
    var_2 = builtin_block_dim();
    var_3 = &((var_layout).row_lanes);
    var_5 = wp::load(var_3);
    var_4 = lanes_of_0(var_1, var_2, var_5);
    // scratch = buffers.scratch                                                              <L 291>
    var_6 = &((var_buffers).scratch);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // window_bonds = buffers.window_bonds                                                    <L 292>
    var_9 = &((var_buffers).window_bonds);
    var_11 = wp::load(var_9);
    var_10 = wp::copy(var_11);
    // votes = buffers.votes                                                                  <L 293>
    var_12 = &((var_buffers).votes);
    var_14 = wp::load(var_12);
    var_13 = wp::copy(var_14);
    // rows = state.shape[2]                                                                  <L 294>
    var_15 = &(var_state.shape);
    var_18 = wp::load(var_15);
    var_17 = wp::extract(var_18, var_16);
    // cols = state.shape[3]                                                                  <L 295>
    var_19 = &(var_state.shape);
    var_22 = wp::load(var_19);
    var_21 = wp::extract(var_22, var_20);
    // section = layout.section                                                               <L 296>
    var_23 = &((var_layout).section);
    var_25 = wp::load(var_23);
    var_24 = wp::copy(var_25);
    // stage_a = 2 * section                                                                  <L 297>
    var_27 = wp::mul(var_26, var_24);
    // stage_b = 3 * section                                                                  <L 298>
    var_29 = wp::mul(var_28, var_24);
    // acc = 4 * section                                                                      <L 299>
    var_31 = wp::mul(var_30, var_24);
    // rate0 = 5 * section                                                                    <L 300>
    var_33 = wp::mul(var_32, var_24);
    // tip = window_tip[r]                                                                    <L 301>
    var_34 = wp::address(var_window_tip, var_0);
    var_37 = wp::load(var_34, var_window_tip, var_36);
    var_35 = wp::copy(var_37);
    // running = active[r] != 0                                                               <L 302>
    var_38 = wp::address(var_active, var_0);
    var_42 = wp::load(var_38, var_active, var_41);
    var_40 = (var_42 != var_39);
    // entered = running  # a replica that stops in this launch finishes here (its parked flaps)       <L 303>
    var_43 = wp::copy(var_40);
    // t = time[r]                                                                            <L 304>
    var_44 = wp::address(var_time, var_0);
    var_47 = wp::load(var_44, var_time, var_46);
    var_45 = wp::copy(var_47);
    // h = step[r]                                                                            <L 305>
    var_48 = wp::address(var_step, var_0);
    var_51 = wp::load(var_48, var_step, var_50);
    var_49 = wp::copy(var_51);
    // last_advance = advance[r, 0]                                                           <L 306>
    var_53 = wp::address(var_advance, var_0, var_52);
    var_56 = wp::load(var_53, var_advance, var_55);
    var_54 = wp::copy(var_56);
    // interval = advance[r, 1]                                                               <L 307>
    var_58 = wp::address(var_advance, var_0, var_57);
    var_61 = wp::load(var_58, var_advance, var_60);
    var_59 = wp::copy(var_61);
    // if lane == 0:  # lane 0 writes the scalars only after the first iteration's load barrier       <L 308>
    var_63 = (var_1 == var_62);
    if (var_63) {
        // clear_votes(votes, 0, r)                                                           <L 309>
        clear_votes_0(var_13, var_64, var_0);
    }
    // held = int(0)  # which of sections 0 and 1 holds the accepted window                   <L 310>
    var_66 = wp::int(var_65);
    // loaded = int(1)  # 1: the window must be (re)loaded from the lattice state             <L 311>
    var_68 = wp::int(var_67);
    // w = window_at(layout, r, tip, rows, cols)  # the window of the current iteration       <L 312>
    var_69 = window_at_0(var_layout, var_0, var_35, var_17, var_21);
    // for it in range(iterations):                                                           <L 313>
    var_70 = wp::range(var_iterations);
    start_for_0:;
        if (iter_cmp(var_70) == 0) goto end_for_0;
        var_71 = wp::iter_next(var_70);
        // slot = it % 2                                                                      <L 314>
        var_73 = wp::mod(var_71, var_72);
        // w = window_at(layout, r, tip, rows, cols)                                          <L 315>
        var_74 = window_at_0(var_layout, var_0, var_35, var_17, var_21);
        // base = held * section                                                              <L 316>
        var_75 = wp::mul(var_66, var_24);
        // if not running:                                                                    <L 317>
        var_76 = wp::unot(var_40);
        if (var_76) {
            // leave_launch(state, bonds, scratch, wake, stop_reason, base, w, lanes, entered, running, loaded, t,       <L 318>
            // min_step, events)                                                              <L 319>
            leave_launch_0(var_state, var_bonds, var_7, var_wake, var_stop_reason, var_75, var_74, var_4, var_43, var_40, var_68, var_45, var_min_step, var_events);
            // return                                                                         <L 320>
            return;
        }
        // if loaded == 1:                                                                    <L 321>
        var_78 = (var_68 == var_77);
        if (var_78) {
            // load_window(state, bonds, scratch, window_bonds, base, w, lanes)               <L 322>
            load_window_0(var_state, var_bonds, var_7, var_10, var_75, var_74, var_4);
            // loaded = 0                                                                     <L 323>
            // block_barrier()                                                                <L 324>
            block_barrier_0();
        }
        var_80 = wp::where(var_78, var_79, var_68);
        // trial = (1 - held) * section                                                       <L 325>
        var_82 = wp::sub(var_81, var_66);
        var_83 = wp::mul(var_82, var_24);
        // h = clamp_step(h, t, wake.failure[r], min_step)                                    <L 326>
        var_84 = &((var_wake).failure);
        var_85 = wp::load(var_84);
        var_86 = wp::address(var_85, var_0);
        var_89 = wp::load(var_86, var_85, var_88);
        var_87 = clamp_step_0(var_49, var_45, var_89, var_min_step);
        // h = capped_step(h, t, last_advance, interval, steps_per_advance,                   <L 327>
        // nominal_step * wp.float64(FIRST_STEP_FRACTION))                                    <L 328>
        var_91 = 0.015625;
        var_92 = wp::mul(var_nominal_step, var_91);
        var_93 = capped_step_0(var_87, var_45, var_54, var_59, var_steps_per_advance, var_92);
        // hf = wp.float32(h)                                                                 <L 329>
        var_94 = wp::float32(var_93);
        // top_rate = wp.float32(top_speed[r])                                                <L 330>
        var_95 = wp::address(var_top_speed, var_0);
        var_98 = wp::load(var_95, var_top_speed, var_97);
        var_96 = wp::float32(var_98);
        // for stage in range(4):                                                             <L 331>
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_100 = wp::address(var_top_offset, var_0);
        var_101 = wp::address(var_top_speed, var_0);
        var_103 = wp::extract(var_102, var_99);
        var_104 = wp::float64(var_103);
        var_105 = wp::mul(var_104, var_93);
        var_106 = wp::add(var_45, var_105);
        var_109 = wp::load(var_100, var_top_offset, var_108);
        var_111 = wp::load(var_101, var_top_speed, var_110);
        var_107 = top_displacement_0(var_109, var_111, var_106);
        // src = stage_a                                                                      <L 333>
        var_112 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_113 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_115 = (var_99 == var_114);
        if (var_115) {
            // src = base                                                                     <L 336>
            var_116 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_118 = (var_99 == var_117);
            if (var_118) {
                // dst = stage_b                                                              <L 338>
                var_119 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_121 = (var_99 == var_120);
                if (var_121) {
                    // src = stage_b                                                          <L 340>
                    var_122 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_123 = wp::copy(var_83);
                }
                var_124 = wp::where(var_121, var_122, var_112);
                var_125 = wp::where(var_121, var_113, var_123);
            }
            var_126 = wp::where(var_118, var_112, var_124);
            var_127 = wp::where(var_118, var_119, var_125);
        }
        var_128 = wp::where(var_115, var_116, var_126);
        var_129 = wp::where(var_115, var_113, var_127);
        // if wp.static(column_walk):                                                         <L 343>
        // column_walk_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 344>
        // top_rate, relax_rate)                                                              <L 345>
        column_walk_rk4_stage_0(var_7, var_10, var_74, var_4, var_99, var_128, var_129, var_75, var_31, var_33, var_94, var_107, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_133 = (var_99 == var_132);
        var_131 = var_133;
        if (var_131) {
            var_135 = (var_1 == var_134);
            var_131 = var_131 && var_135;
        }
        if (var_131) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_137 = wp::sub(var_136, var_73);
            clear_votes_0(var_13, var_137, var_0);
        }
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_139 = wp::address(var_top_offset, var_0);
        var_140 = wp::address(var_top_speed, var_0);
        var_141 = wp::extract(var_102, var_138);
        var_142 = wp::float64(var_141);
        var_143 = wp::mul(var_142, var_93);
        var_144 = wp::add(var_45, var_143);
        var_147 = wp::load(var_139, var_top_offset, var_146);
        var_149 = wp::load(var_140, var_top_speed, var_148);
        var_145 = top_displacement_0(var_147, var_149, var_144);
        // src = stage_a                                                                      <L 333>
        var_150 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_151 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_153 = (var_138 == var_152);
        if (var_153) {
            // src = base                                                                     <L 336>
            var_154 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_156 = (var_138 == var_155);
            if (var_156) {
                // dst = stage_b                                                              <L 338>
                var_157 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_159 = (var_138 == var_158);
                if (var_159) {
                    // src = stage_b                                                          <L 340>
                    var_160 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_161 = wp::copy(var_83);
                }
                var_162 = wp::where(var_159, var_160, var_150);
                var_163 = wp::where(var_159, var_151, var_161);
            }
            var_164 = wp::where(var_156, var_150, var_162);
            var_165 = wp::where(var_156, var_157, var_163);
        }
        var_166 = wp::where(var_153, var_154, var_164);
        var_167 = wp::where(var_153, var_151, var_165);
        // if wp.static(column_walk):                                                         <L 343>
        // column_walk_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 344>
        // top_rate, relax_rate)                                                              <L 345>
        column_walk_rk4_stage_0(var_7, var_10, var_74, var_4, var_138, var_166, var_167, var_75, var_31, var_33, var_94, var_145, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_171 = (var_138 == var_170);
        var_169 = var_171;
        if (var_169) {
            var_173 = (var_1 == var_172);
            var_169 = var_169 && var_173;
        }
        if (var_169) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_175 = wp::sub(var_174, var_73);
            clear_votes_0(var_13, var_175, var_0);
        }
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_177 = wp::address(var_top_offset, var_0);
        var_178 = wp::address(var_top_speed, var_0);
        var_179 = wp::extract(var_102, var_176);
        var_180 = wp::float64(var_179);
        var_181 = wp::mul(var_180, var_93);
        var_182 = wp::add(var_45, var_181);
        var_185 = wp::load(var_177, var_top_offset, var_184);
        var_187 = wp::load(var_178, var_top_speed, var_186);
        var_183 = top_displacement_0(var_185, var_187, var_182);
        // src = stage_a                                                                      <L 333>
        var_188 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_189 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_191 = (var_176 == var_190);
        if (var_191) {
            // src = base                                                                     <L 336>
            var_192 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_194 = (var_176 == var_193);
            if (var_194) {
                // dst = stage_b                                                              <L 338>
                var_195 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_197 = (var_176 == var_196);
                if (var_197) {
                    // src = stage_b                                                          <L 340>
                    var_198 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_199 = wp::copy(var_83);
                }
                var_200 = wp::where(var_197, var_198, var_188);
                var_201 = wp::where(var_197, var_189, var_199);
            }
            var_202 = wp::where(var_194, var_188, var_200);
            var_203 = wp::where(var_194, var_195, var_201);
        }
        var_204 = wp::where(var_191, var_192, var_202);
        var_205 = wp::where(var_191, var_189, var_203);
        // if wp.static(column_walk):                                                         <L 343>
        // column_walk_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 344>
        // top_rate, relax_rate)                                                              <L 345>
        column_walk_rk4_stage_0(var_7, var_10, var_74, var_4, var_176, var_204, var_205, var_75, var_31, var_33, var_94, var_183, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_209 = (var_176 == var_208);
        var_207 = var_209;
        if (var_207) {
            var_211 = (var_1 == var_210);
            var_207 = var_207 && var_211;
        }
        if (var_207) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_213 = wp::sub(var_212, var_73);
            clear_votes_0(var_13, var_213, var_0);
        }
        // top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)       <L 332>
        var_215 = wp::address(var_top_offset, var_0);
        var_216 = wp::address(var_top_speed, var_0);
        var_217 = wp::extract(var_102, var_214);
        var_218 = wp::float64(var_217);
        var_219 = wp::mul(var_218, var_93);
        var_220 = wp::add(var_45, var_219);
        var_223 = wp::load(var_215, var_top_offset, var_222);
        var_225 = wp::load(var_216, var_top_speed, var_224);
        var_221 = top_displacement_0(var_223, var_225, var_220);
        // src = stage_a                                                                      <L 333>
        var_226 = wp::copy(var_27);
        // dst = stage_a                                                                      <L 334>
        var_227 = wp::copy(var_27);
        // if stage == 0:                                                                     <L 335>
        var_229 = (var_214 == var_228);
        if (var_229) {
            // src = base                                                                     <L 336>
            var_230 = wp::copy(var_75);
        }
        else {
            // elif stage == 1:                                                               <L 337>
            var_232 = (var_214 == var_231);
            if (var_232) {
                // dst = stage_b                                                              <L 338>
                var_233 = wp::copy(var_29);
            }
            else {
                // elif stage == 2:                                                           <L 339>
                var_235 = (var_214 == var_234);
                if (var_235) {
                    // src = stage_b                                                          <L 340>
                    var_236 = wp::copy(var_29);
                }
                else {
                    // dst = trial                                                            <L 342>
                    var_237 = wp::copy(var_83);
                }
                var_238 = wp::where(var_235, var_236, var_226);
                var_239 = wp::where(var_235, var_227, var_237);
            }
            var_240 = wp::where(var_232, var_226, var_238);
            var_241 = wp::where(var_232, var_233, var_239);
        }
        var_242 = wp::where(var_229, var_230, var_240);
        var_243 = wp::where(var_229, var_227, var_241);
        // if wp.static(column_walk):                                                         <L 343>
        // column_walk_rk4_stage(scratch, window_bonds, w, lanes, stage, src, dst, base, acc, rate0, hf, top,       <L 344>
        // top_rate, relax_rate)                                                              <L 345>
        column_walk_rk4_stage_0(var_7, var_10, var_74, var_4, var_214, var_242, var_243, var_75, var_31, var_33, var_94, var_221, var_96, var_relax_rate);
        // block_barrier()                                                                    <L 349>
        block_barrier_0();
        // if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 350>
        var_247 = (var_214 == var_246);
        var_245 = var_247;
        if (var_245) {
            var_249 = (var_1 == var_248);
            var_245 = var_245 && var_249;
        }
        if (var_245) {
            // clear_votes(votes, 1 - slot, r)                                                <L 351>
            var_251 = wp::sub(var_250, var_73);
            clear_votes_0(var_13, var_251, var_0);
        }
        // mine = window_crossings(scratch, window_bonds, w, lanes, trial, base, rate0, hf, rule)       <L 352>
        var_252 = window_crossings_0(var_7, var_10, var_74, var_4, var_83, var_75, var_33, var_94, var_rule);
        // if mine[0] < wp.float32(2.0):                                                      <L 353>
        var_254 = wp::extract(var_252, var_253);
        var_256 = wp::float32(var_255);
        var_257 = (var_254 < var_256);
        if (var_257) {
            // wp.atomic_min(votes, slot, r, VOTE_CROSSING, mine[0])                          <L 354>
            var_260 = wp::extract(var_252, var_259);
            var_261 = wp::atomic_min(var_13, var_73, var_0, var_258, var_260);
        }
        // if mine[1] > wp.float32(0.0):                                                      <L 355>
        var_263 = wp::extract(var_252, var_262);
        var_265 = wp::float32(var_264);
        var_266 = (var_263 > var_265);
        if (var_266) {
            // wp.atomic_max(votes, slot, r, VOTE_AT_CRITICAL, mine[1])                       <L 356>
            var_269 = wp::extract(var_252, var_268);
            var_270 = wp::atomic_max(var_13, var_73, var_0, var_267, var_269);
        }
        // if mine[2] > wp.float32(0.0):                                                      <L 357>
        var_272 = wp::extract(var_252, var_271);
        var_274 = wp::float32(var_273);
        var_275 = (var_272 > var_274);
        if (var_275) {
            // wp.atomic_max(votes, slot, r, VOTE_UNSTABLE, mine[2])                          <L 358>
            var_278 = wp::extract(var_252, var_277);
            var_279 = wp::atomic_max(var_13, var_73, var_0, var_276, var_278);
        }
        // block_barrier()                                                                    <L 359>
        block_barrier_0();
        // crossing = votes[slot, r, VOTE_CROSSING]                                           <L 360>
        var_280 = wp::address(var_13, var_73, var_0, var_258);
        var_283 = wp::load(var_280, var_13, var_282);
        var_281 = wp::copy(var_283);
        // if votes[slot, r, VOTE_UNSTABLE] > wp.float32(0.0):                                <L 361>
        var_284 = wp::address(var_13, var_73, var_0, var_276);
        var_286 = wp::float32(var_285);
        var_289 = wp::load(var_284, var_13, var_288);
        var_287 = (var_289 > var_286);
        if (var_287) {
            // if lane == 0:                                                                  <L 362>
            var_291 = (var_1 == var_290);
            if (var_291) {
                // blowup[r] = 1                                                              <L 363>
                wp::array_store(var_blowup, var_0, var_292);
                // active[r] = 0                                                              <L 364>
                wp::array_store(var_active, var_0, var_293);
            }
            // store_window(state, scratch, base, w, lanes)                                   <L 365>
            store_window_0(var_state, var_7, var_75, var_74, var_4);
            // return                                                                         <L 366>
            return;
        }
        // if crossing < wp.float32(1.0) and h > min_step:                                    <L 367>
        var_296 = wp::float32(var_295);
        var_297 = (var_281 < var_296);
        var_294 = var_297;
        if (var_294) {
            var_298 = (var_93 > var_min_step);
            var_294 = var_294 && var_298;
        }
        if (var_294) {
            // h = wp.max(h * wp.float64(crossing), min_step)                                 <L 368>
            var_299 = wp::float64(var_281);
            var_300 = wp::mul(var_93, var_299);
            var_301 = wp::max(var_300, var_min_step);
            // if lane == 0:                                                                  <L 369>
            var_303 = (var_1 == var_302);
            if (var_303) {
                // step[r] = h                                                                <L 370>
                wp::array_store(var_step, var_0, var_301);
            }
            // continue                                                                       <L 371>
            wp::assign(var_49, var_301);
            wp::assign(var_68, var_80);
            wp::assign(var_69, var_74);
            goto start_for_0;
        }
        var_304 = wp::where(var_294, var_49, var_93);
        var_305 = wp::where(var_294, var_68, var_80);
        var_306 = wp::where(var_294, var_69, var_74);
        // held = 1 - held                                                                    <L 373>
        var_308 = wp::sub(var_307, var_66);
        // base = trial                                                                       <L 374>
        var_309 = wp::copy(var_83);
        // t = t + h                                                                          <L 375>
        var_310 = wp::add(var_45, var_304);
        // h = clamp_step(clamp_step(nominal_step, t, landing_time[r], min_step), t, stop_time[r], min_step)       <L 376>
        var_311 = wp::address(var_landing_time, var_0);
        var_314 = wp::load(var_311, var_landing_time, var_313);
        var_312 = clamp_step_0(var_nominal_step, var_310, var_314, var_min_step);
        var_315 = wp::address(var_stop_time, var_0);
        var_318 = wp::load(var_315, var_stop_time, var_317);
        var_316 = clamp_step_0(var_312, var_310, var_318, var_min_step);
        // if lane == 0:                                                                      <L 377>
        var_320 = (var_1 == var_319);
        if (var_320) {
            // step[r] = h                                                                    <L 378>
            wp::array_store(var_step, var_0, var_316);
        }
        // running = accept_time(time, stop_time, stop_reason, active, wake, r, lane, t, min_step)       <L 379>
        var_321 = accept_time_0(var_time, var_stop_time, var_stop_reason, var_active, var_wake, var_0, var_1, var_310, var_min_step);
        // if votes[slot, r, VOTE_AT_CRITICAL] == wp.float32(0.0):                            <L 380>
        var_322 = wp::address(var_13, var_73, var_0, var_267);
        var_324 = wp::float32(var_323);
        var_327 = wp::load(var_322, var_13, var_326);
        var_325 = (var_327 == var_324);
        if (var_325) {
            // continue                                                                       <L 381>
            wp::assign(var_40, var_321);
            wp::assign(var_45, var_310);
            wp::assign(var_49, var_316);
            wp::assign(var_66, var_308);
            wp::assign(var_68, var_305);
            wp::assign(var_69, var_306);
            goto start_for_0;
        }
        var_328 = wp::where(var_325, var_40, var_321);
        var_329 = wp::where(var_325, var_45, var_310);
        var_330 = wp::where(var_325, var_49, var_316);
        var_331 = wp::where(var_325, var_66, var_308);
        var_332 = wp::where(var_325, var_68, var_305);
        var_333 = wp::where(var_325, var_69, var_306);
        // if break_and_vote(bonds, window_bonds, scratch, votes, slot, base, w, lanes, t, rule, tip, events,       <L 382>
        // active, stop_reason):                                                              <L 383>
        var_334 = break_and_vote_0(var_bonds, var_10, var_7, var_13, var_73, var_309, var_333, var_4, var_329, var_rule, var_35, var_events, var_active, var_stop_reason);
        if (var_334) {
            // running = False                                                                <L 384>
        }
        var_336 = wp::where(var_334, var_335, var_328);
        // new_tip = follow_tip(state, bonds, scratch, wake, base, w, lanes, layout, t, tip, rule.crack_row,       <L 386>
        var_337 = &((var_rule).crack_row);
        // top_offset[r], top_speed[r], stop_time[r])                                         <L 387>
        var_338 = wp::address(var_top_offset, var_0);
        var_339 = wp::address(var_top_speed, var_0);
        var_340 = wp::address(var_stop_time, var_0);
        var_342 = wp::load(var_337);
        var_344 = wp::load(var_338, var_top_offset, var_343);
        var_346 = wp::load(var_339, var_top_speed, var_345);
        var_348 = wp::load(var_340, var_stop_time, var_347);
        var_341 = follow_tip_0(var_state, var_bonds, var_7, var_wake, var_309, var_333, var_4, var_layout, var_329, var_35, var_342, var_344, var_346, var_348);
        // if new_tip != tip:                                                                 <L 388>
        var_349 = (var_341 != var_35);
        if (var_349) {
            // interval = t - last_advance                                                    <L 389>
            var_350 = wp::sub(var_329, var_54);
            // last_advance = t                                                               <L 390>
            var_351 = wp::copy(var_329);
            // tip = new_tip                                                                  <L 391>
            var_352 = wp::copy(var_341);
            // loaded = 1                                                                     <L 392>
            // if lane == 0:                                                                  <L 393>
            var_355 = (var_1 == var_354);
            if (var_355) {
                // window_tip[r] = tip                                                        <L 394>
                wp::array_store(var_window_tip, var_0, var_352);
                // advance[r, 0] = last_advance                                               <L 395>
                wp::array_store(var_advance, var_0, var_356, var_351);
                // advance[r, 1] = interval                                                   <L 396>
                wp::array_store(var_advance, var_0, var_357, var_350);
            }
        }
        var_358 = wp::where(var_349, var_352, var_35);
        var_359 = wp::where(var_349, var_351, var_54);
        var_360 = wp::where(var_349, var_350, var_59);
        var_361 = wp::where(var_349, var_353, var_332);
        wp::assign(var_35, var_358);
        wp::assign(var_40, var_336);
        wp::assign(var_45, var_329);
        wp::assign(var_49, var_330);
        wp::assign(var_54, var_359);
        wp::assign(var_59, var_360);
        wp::assign(var_66, var_331);
        wp::assign(var_68, var_361);
        wp::assign(var_69, var_333);
        goto start_for_0;
    end_for_0:;
    // leave_launch(state, bonds, scratch, wake, stop_reason, held * section, w, lanes, entered, running, loaded, t,       <L 398>
    var_362 = wp::mul(var_66, var_24);
    // min_step, events)                                                                      <L 399>
    leave_launch_0(var_state, var_bonds, var_7, var_wake, var_stop_reason, var_362, var_69, var_4, var_43, var_40, var_68, var_45, var_min_step, var_events);
}



struct _window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_block_payload_forward
{
    wp_args__window_iterations_kernel__locals__multi_window_iterations_bd524022* args;
    wp::tile_shared_storage_t* tile_mem;
    size_t block_first;
};

static void _window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_block_thunk_forward(
    void* dim_ptr, size_t, int lane, void* payload_ptr)
{
    wp::launch_bounds_t<2>* dim = (wp::launch_bounds_t<2>*)dim_ptr;
    _window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_block_payload_forward* payload = (_window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_block_payload_forward*)payload_ptr;
    wp::tile_shared_storage_t::bind(payload->tile_mem);
    const size_t task_index = payload->block_first + (size_t)lane;
    _window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_kernel_forward<false>(*dim, task_index, payload->args);
}

extern "C" {

// Python CPU entry points
WP_API void _window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__window_iterations_kernel__locals__multi_window_iterations_bd524022 *_wp_args)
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
        _window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_block_payload_forward payload = { _wp_args, &tile_mem, block_first };
        if (!wp_cpu_run_block(
                WP_TILE_BLOCK_DIM, active_count, &_window_iterations_kernel__locals__multi_window_iterations_bd524022_cpu_block_thunk_forward, dim, block_id, &payload))
            return;
        block_first += (size_t)active_count;
        ++block_id;
    }
}

} // extern C

