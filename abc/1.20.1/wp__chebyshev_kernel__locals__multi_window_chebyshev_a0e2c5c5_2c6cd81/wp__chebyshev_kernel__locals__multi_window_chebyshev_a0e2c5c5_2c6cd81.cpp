#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 10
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




struct SeriesTables_06fef5af
{
    wp::array_t<wp::float64> series;
    wp::array_t<wp::vec_t<8, wp::float64>> samples;
    wp::array_t<wp::int32> order;
    wp::array_t<wp::float64> passes;
    wp::float64 spectral_radius;
    wp::float64 longest;
    wp::int32 max_order;
    wp::float64 tolerance;


    SeriesTables_06fef5af() = default;
    CUDA_CALLABLE SeriesTables_06fef5af(wp::array_t<wp::float64> const& series,
    wp::array_t<wp::vec_t<8, wp::float64>> const& samples = {},
    wp::array_t<wp::int32> const& order = {},
    wp::array_t<wp::float64> const& passes = {},
    wp::float64 const& spectral_radius = {},
    wp::float64 const& longest = {},
    wp::int32 const& max_order = {},
    wp::float64 const& tolerance = {})
        : series{series}
        , samples{samples}
        , order{order}
        , passes{passes}
        , spectral_radius{spectral_radius}
        , longest{longest}
        , max_order{max_order}
        , tolerance{tolerance}

    {
    }

    CUDA_CALLABLE SeriesTables_06fef5af& operator += (const SeriesTables_06fef5af& rhs)
    {    spectral_radius += rhs.spectral_radius;
    longest += rhs.longest;
    max_order += rhs.max_order;
    tolerance += rhs.tolerance;

        return *this;}

};

static CUDA_CALLABLE void adj_SeriesTables_06fef5af(wp::array_t<wp::float64> const&,
    wp::array_t<wp::vec_t<8, wp::float64>> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::float64> const&,
    wp::float64 const&,
    wp::float64 const&,
    wp::int32 const&,
    wp::float64 const&,
    wp::array_t<wp::float64> & adj_series,
    wp::array_t<wp::vec_t<8, wp::float64>> & adj_samples,
    wp::array_t<wp::int32> & adj_order,
    wp::array_t<wp::float64> & adj_passes,
    wp::float64 & adj_spectral_radius,
    wp::float64 & adj_longest,
    wp::int32 & adj_max_order,
    wp::float64 & adj_tolerance,
    SeriesTables_06fef5af & adj_ret)
{
    adj_series = adj_ret.series;
    adj_samples = adj_ret.samples;
    adj_order = adj_ret.order;
    adj_passes = adj_ret.passes;
    adj_spectral_radius += adj_ret.spectral_radius;
    adj_longest += adj_ret.longest;
    adj_max_order += adj_ret.max_order;
    adj_tolerance += adj_ret.tolerance;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE SeriesTables_06fef5af add(const SeriesTables_06fef5af& a, const SeriesTables_06fef5af& b)
{
    return SeriesTables_06fef5af();
}

static CUDA_CALLABLE void adj_atomic_add(SeriesTables_06fef5af* p, SeriesTables_06fef5af t)
{
    wp::adj_atomic_add(&p->series, t.series);
    wp::adj_atomic_add(&p->samples, t.samples);
    wp::adj_atomic_add(&p->order, t.order);
    wp::adj_atomic_add(&p->passes, t.passes);
    wp::adj_atomic_add(&p->spectral_radius, t.spectral_radius);
    wp::adj_atomic_add(&p->longest, t.longest);
    wp::adj_atomic_add(&p->max_order, t.max_order);
    wp::adj_atomic_add(&p->tolerance, t.tolerance);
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


// /work/main/warpcrack/window/chebyshev.py:283
static void set_weights_0(
    wp::array_t<wp::vec_t<4, wp::float32>> var_weights,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::float32 var_scale)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    wp::int32* var_4;
    wp::int32 var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    wp::int32* var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    wp::int32 var_11;
    wp::int32* var_12;
    wp::range_t var_13;
    wp::int32 var_14;
    wp::int32 var_15;
    bool var_16;
    wp::int32* var_17;
    bool var_18;
    wp::int32 var_19;
    wp::int32* var_20;
    bool var_21;
    wp::int32 var_22;
    wp::int32 var_23;
    wp::int32* var_24;
    wp::int32* var_25;
    wp::range_t var_26;
    wp::int32 var_27;
    wp::int32 var_28;
    wp::int32 var_29;
    bool var_30;
    const wp::int32 var_31 = 0;
    bool var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    bool var_35;
    wp::int32* var_36;
    wp::int32 var_37;
    wp::int32 var_38;
    wp::int32 var_39;
    wp::uint8* var_40;
    wp::uint8 var_41;
    const wp::int32 var_42 = 1;
    wp::uint8 var_43;
    const wp::float32 var_44 = 0.0;
    wp::vec_t<4, wp::float32> var_45;
    const wp::uint8 var_46 = 1;
    wp::uint8 var_47;
    const wp::int32 var_48 = 0;
    wp::uint8 var_49;
    bool var_50;
    const wp::int32 var_51 = 0;
    wp::int32* var_52;
    wp::int32 var_53;
    wp::int32 var_54;
    wp::uint8* var_55;
    wp::uint8 var_56;
    const wp::int32 var_57 = 1;
    wp::uint8 var_58;
    const wp::int32 var_59 = 0;
    wp::uint8 var_60;
    bool var_61;
    const wp::int32 var_62 = 1;
    bool var_63;
    wp::int32* var_64;
    bool var_65;
    wp::int32 var_66;
    const wp::uint8 var_67 = 2;
    wp::uint8 var_68;
    const wp::int32 var_69 = 0;
    wp::uint8 var_70;
    bool var_71;
    const wp::int32 var_72 = 2;
    bool var_73;
    wp::int32* var_74;
    bool var_75;
    wp::int32 var_76;
    wp::int32* var_77;
    wp::int32 var_78;
    wp::int32 var_79;
    wp::uint8* var_80;
    wp::uint8 var_81;
    const wp::int32 var_82 = 1;
    wp::uint8 var_83;
    const wp::int32 var_84 = 0;
    wp::uint8 var_85;
    bool var_86;
    const wp::int32 var_87 = 3;
    //---------
    // forward
    // def set_weights(weights: wp.array(dtype=wp.vec4), window_bonds: wp.array(dtype=wp.uint8), w: Window, lanes: Lanes,       <L 284>
    // rows = w.rows                                                                          <L 289>
    var_0 = &((var_w).rows);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 290>
    var_3 = &((var_w).first);
    var_4 = &((var_lanes).lane_col);
    var_6 = wp::load(var_3);
    var_7 = wp::load(var_4);
    var_5 = wp::add(var_6, var_7);
    var_8 = &((var_w).last);
    var_11 = wp::load(var_8);
    var_10 = wp::add(var_11, var_9);
    var_12 = &((var_lanes).col_lanes);
    var_14 = wp::load(var_12);
    var_13 = wp::range(var_5, var_10, var_14);
    start_for_0:;
        if (iter_cmp(var_13) == 0) goto end_for_0;
        var_15 = wp::iter_next(var_13);
        // coupled = i >= w.lo and i <= w.hi                                                  <L 291>
        var_17 = &((var_w).lo);
        var_19 = wp::load(var_17);
        var_18 = (var_15 >= var_19);
        var_16 = var_18;
        if (var_16) {
            var_20 = &((var_w).hi);
            var_22 = wp::load(var_20);
            var_21 = (var_15 <= var_22);
            var_16 = var_16 && var_21;
        }
        // cb = column_start(w, i)                                                            <L 292>
        var_23 = column_start_0(var_w, var_15);
        // for j in range(lanes.lane_row, rows, lanes.row_lanes):                             <L 293>
        var_24 = &((var_lanes).lane_row);
        var_25 = &((var_lanes).row_lanes);
        var_27 = wp::load(var_24);
        var_28 = wp::load(var_25);
        var_26 = wp::range(var_27, var_1, var_28);
        start_for_2:;
            if (iter_cmp(var_26) == 0) goto end_for_2;
            var_29 = wp::iter_next(var_26);
            // if j == 0 or j == rows - 1:                                                    <L 294>
            var_32 = (var_29 == var_31);
            var_30 = var_32;
            if (!var_30) {
                var_34 = wp::sub(var_1, var_33);
                var_35 = (var_29 == var_34);
                var_30 = var_30 || var_35;
            }
            if (var_30) {
                // continue                                                                   <L 295>
                goto start_for_2;
            }
            // e = cb + j * w.sj                                                              <L 296>
            var_36 = &((var_w).sj);
            var_38 = wp::load(var_36);
            var_37 = wp::mul(var_29, var_38);
            var_39 = wp::add(var_23, var_37);
            // b = window_bonds[e]                                                            <L 297>
            var_40 = wp::address(var_window_bonds, var_39);
            var_43 = wp::load(var_40, var_window_bonds, var_42);
            var_41 = wp::copy(var_43);
            // rates = wp.vec4(0.0)                                                           <L 298>
            var_45 = wp::vec_t<4, wp::float32>(var_44);
            // if (b & BOND_UP) != wp.uint8(0):                                               <L 299>
            var_47 = wp::bit_and(var_41, var_46);
            var_49 = wp::uint8(var_48);
            var_50 = (var_47 != var_49);
            if (var_50) {
                // rates[0] = scale                                                           <L 300>
                wp::assign_inplace(var_45, var_51, var_scale);
            }
            // if (window_bonds[e - w.sj] & BOND_UP) != wp.uint8(0):                          <L 301>
            var_52 = &((var_w).sj);
            var_54 = wp::load(var_52);
            var_53 = wp::sub(var_39, var_54);
            var_55 = wp::address(var_window_bonds, var_53);
            var_58 = wp::load(var_55, var_window_bonds, var_57);
            var_56 = wp::bit_and(var_58, var_46);
            var_60 = wp::uint8(var_59);
            var_61 = (var_56 != var_60);
            if (var_61) {
                // rates[1] = scale                                                           <L 302>
                wp::assign_inplace(var_45, var_62, var_scale);
            }
            // if coupled and i < w.last and (b & BOND_RIGHT) != wp.uint8(0):                 <L 303>
            var_63 = var_16;
            if (var_63) {
                var_64 = &((var_w).last);
                var_66 = wp::load(var_64);
                var_65 = (var_15 < var_66);
                var_63 = var_63 && var_65;
            }
            if (var_63) {
                var_68 = wp::bit_and(var_41, var_67);
                var_70 = wp::uint8(var_69);
                var_71 = (var_68 != var_70);
                var_63 = var_63 && var_71;
            }
            if (var_63) {
                // rates[2] = scale                                                           <L 304>
                wp::assign_inplace(var_45, var_72, var_scale);
            }
            // if coupled and i > w.first and (window_bonds[e - w.sk] & BOND_RIGHT) != wp.uint8(0):       <L 305>
            var_73 = var_16;
            if (var_73) {
                var_74 = &((var_w).first);
                var_76 = wp::load(var_74);
                var_75 = (var_15 > var_76);
                var_73 = var_73 && var_75;
            }
            if (var_73) {
                var_77 = &((var_w).sk);
                var_79 = wp::load(var_77);
                var_78 = wp::sub(var_39, var_79);
                var_80 = wp::address(var_window_bonds, var_78);
                var_83 = wp::load(var_80, var_window_bonds, var_82);
                var_81 = wp::bit_and(var_83, var_67);
                var_85 = wp::uint8(var_84);
                var_86 = (var_81 != var_85);
                var_73 = var_73 && var_86;
            }
            if (var_73) {
                // rates[3] = scale                                                           <L 306>
                wp::assign_inplace(var_45, var_87, var_scale);
            }
            // weights[e] = rates                                                             <L 307>
            wp::array_store(var_weights, var_39, var_45);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
}


// /work/main/warpcrack/window/chebyshev.py:845
static void _chebyshev_kernel__locals__update_weights_8(
    wp::array_t<wp::vec_t<4, wp::float32>> var_weights,
    wp::array_t<wp::float32> var_column_weights,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_span,
    wp::float32 var_scale)
{
    //---------
    // primal vars
    const bool var_0 = false;
    //---------
    // forward
    // def update_weights(weights: wp.array(dtype=wp.vec4), column_weights: wp.array2d(dtype=column),       <L 846>
    // if wp.static(by_column):                                                               <L 849>
    // set_weights(weights, window_bonds, w, lanes, scale)                                    <L 852>
    set_weights_0(var_weights, var_window_bonds, var_w, var_lanes, var_scale);
}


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


// /work/main/warpcrack/window/chebyshev.py:275
static wp::int32 vector_section_0(
    wp::int32 var_n,
    wp::int32 var_base,
    wp::int32 var_section)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::int32 var_2 = 2;
    wp::int32 var_3;
    wp::int32 var_4;
    //---------
    // forward
    // def vector_section(n: int, base: int, section: int) -> int:                            <L 276>
    // if n == 0:                                                                             <L 278>
    var_1 = (var_n == var_0);
    if (var_1) {
        // return base                                                                        <L 279>
        return var_base;
    }
    // return (2 + n) * section                                                               <L 280>
    var_3 = wp::add(var_2, var_n);
    var_4 = wp::mul(var_3, var_section);
    return var_4;
}


// /work/main/warpcrack/window/chebyshev.py:322
static void recurrence_update_0(
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_e,
    wp::int32 var_n,
    wp::int32 var_m,
    wp::float32 var_u_here,
    wp::float32 var_q,
    wp::int32 var_prev,
    wp::int32 var_dst,
    wp::int32 var_bound,
    wp::float32 var_bound_scale)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::int32 var_4;
    const wp::int32 var_5 = 0;
    bool var_6;
    wp::float32 var_7;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::float32* var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    const wp::int32 var_14 = 1;
    wp::float32 var_15;
    wp::int32 var_16;
    bool var_17;
    const wp::float32 var_18 = 2.0;
    wp::float32 var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::int32 var_22;
    wp::float32* var_23;
    wp::float32 var_24;
    const wp::int32 var_25 = 1;
    wp::float32 var_26;
    wp::int32 var_27;
    //---------
    // forward
    // def recurrence_update(scratch: wp.array(dtype=wp.float32), e: int, n: int, m: int, u_here: wp.float32,       <L 323>
    // if n == 0:                                                                             <L 326>
    var_1 = (var_n == var_0);
    if (var_1) {
        // scratch[bound + e] = bound_scale * wp.abs(q)                                       <L 327>
        var_2 = wp::abs(var_q);
        var_3 = wp::mul(var_bound_scale, var_2);
        var_4 = wp::add(var_bound, var_e);
        wp::array_store(var_scratch, var_4, var_3);
        // if m > 0:                                                                          <L 328>
        var_6 = (var_m > var_5);
        if (var_6) {
            // scratch[dst + e] = u_here + q                                                  <L 329>
            var_7 = wp::add(var_u_here, var_q);
            var_8 = wp::add(var_dst, var_e);
            wp::array_store(var_scratch, var_8, var_7);
        }
    }
    else {
        // scratch[bound + e] = scratch[bound + e] + bound_scale * wp.abs(q)                  <L 331>
        var_9 = wp::add(var_bound, var_e);
        var_10 = wp::address(var_scratch, var_9);
        var_11 = wp::abs(var_q);
        var_12 = wp::mul(var_bound_scale, var_11);
        var_15 = wp::load(var_10, var_scratch, var_14);
        var_13 = wp::add(var_15, var_12);
        var_16 = wp::add(var_bound, var_e);
        wp::array_store(var_scratch, var_16, var_13);
        // if n < m:                                                                          <L 332>
        var_17 = (var_n < var_m);
        if (var_17) {
            // scratch[dst + e] = wp.float32(2.0) * (u_here + q) - scratch[prev + e]          <L 333>
            var_19 = wp::float32(var_18);
            var_20 = wp::add(var_u_here, var_q);
            var_21 = wp::mul(var_19, var_20);
            var_22 = wp::add(var_prev, var_e);
            var_23 = wp::address(var_scratch, var_22);
            var_26 = wp::load(var_23, var_scratch, var_25);
            var_24 = wp::sub(var_21, var_26);
            var_27 = wp::add(var_dst, var_e);
            wp::array_store(var_scratch, var_27, var_24);
        }
    }
}


// /work/main/warpcrack/window/chebyshev.py:336
static void held_rows_update_0(
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_cb,
    wp::int32 var_rows,
    wp::int32 var_sj,
    wp::int32 var_n,
    wp::int32 var_m,
    wp::int32 var_prev,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_bound,
    wp::float32 var_bound_scale,
    wp::float32 var_top_step)
{
    //---------
    // primal vars
    wp::int32 var_0;
    wp::float32* var_1;
    const wp::float32 var_2 = 0.0;
    wp::float32 var_3;
    const wp::int32 var_4 = 1;
    wp::float32 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::float32* var_11;
    const wp::int32 var_12 = 1;
    wp::float32 var_13;
    //---------
    // forward
    // def held_rows_update(scratch: wp.array(dtype=wp.float32), cb: int, rows: int, sj: int, n: int, m: int, prev: int,       <L 337>
    // recurrence_update(scratch, cb, n, m, scratch[src + cb], wp.float32(0.0), prev, dst, bound, bound_scale)       <L 340>
    var_0 = wp::add(var_src, var_cb);
    var_1 = wp::address(var_scratch, var_0);
    var_3 = wp::float32(var_2);
    var_5 = wp::load(var_1, var_scratch, var_4);
    recurrence_update_0(var_scratch, var_cb, var_n, var_m, var_5, var_3, var_prev, var_dst, var_bound, var_bound_scale);
    // top = cb + (rows - 1) * sj                                                             <L 341>
    var_7 = wp::sub(var_rows, var_6);
    var_8 = wp::mul(var_7, var_sj);
    var_9 = wp::add(var_cb, var_8);
    // recurrence_update(scratch, top, n, m, scratch[src + top], top_step, prev, dst, bound, bound_scale)       <L 342>
    var_10 = wp::add(var_src, var_9);
    var_11 = wp::address(var_scratch, var_10);
    var_13 = wp::load(var_11, var_scratch, var_12);
    recurrence_update_0(var_scratch, var_9, var_n, var_m, var_13, var_top_step, var_prev, var_dst, var_bound, var_bound_scale);
}


// /work/main/warpcrack/window/chebyshev.py:310
static wp::float32 scaled_rate_0(
    wp::array_t<wp::float32> var_scratch,
    wp::vec_t<4, wp::float32> var_w,
    wp::int32 var_src,
    wp::int32 var_e,
    wp::int32 var_sk,
    wp::float32 var_u_here,
    wp::float32 var_u_above,
    wp::float32 var_u_below,
    bool var_has_left,
    bool var_has_right)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    const wp::int32 var_4 = 1;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    bool var_9;
    const wp::int32 var_10 = 2;
    wp::float32 var_11;
    wp::int32 var_12;
    wp::int32 var_13;
    wp::float32* var_14;
    wp::float32 var_15;
    const wp::int32 var_16 = 1;
    wp::float32 var_17;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    bool var_21;
    const wp::int32 var_22 = 3;
    wp::float32 var_23;
    wp::int32 var_24;
    wp::int32 var_25;
    wp::float32* var_26;
    wp::float32 var_27;
    const wp::int32 var_28 = 1;
    wp::float32 var_29;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    //---------
    // forward
    // def scaled_rate(scratch: wp.array(dtype=wp.float32), w: wp.vec4, src: int, e: int, sk: int, u_here: wp.float32,       <L 311>
    // q = w[0] * (u_above - u_here) + w[1] * (u_below - u_here)                              <L 314>
    var_1 = wp::extract(var_w, var_0);
    var_2 = wp::sub(var_u_above, var_u_here);
    var_3 = wp::mul(var_1, var_2);
    var_5 = wp::extract(var_w, var_4);
    var_6 = wp::sub(var_u_below, var_u_here);
    var_7 = wp::mul(var_5, var_6);
    var_8 = wp::add(var_3, var_7);
    // if has_right:                                                                          <L 315>
    var_9 = wp::copy(var_has_right);
    if (var_9) {
        // q += w[2] * (scratch[src + e + sk] - u_here)                                       <L 316>
        var_11 = wp::extract(var_w, var_10);
        var_12 = wp::add(var_src, var_e);
        var_13 = wp::add(var_12, var_sk);
        var_14 = wp::address(var_scratch, var_13);
        var_17 = wp::load(var_14, var_scratch, var_16);
        var_15 = wp::sub(var_17, var_u_here);
        var_18 = wp::mul(var_11, var_15);
        var_19 = wp::add(var_8, var_18);
    }
    var_20 = wp::where(var_9, var_19, var_8);
    // if has_left:                                                                           <L 317>
    var_21 = wp::copy(var_has_left);
    if (var_21) {
        // q += w[3] * (scratch[src + e - sk] - u_here)                                       <L 318>
        var_23 = wp::extract(var_w, var_22);
        var_24 = wp::add(var_src, var_e);
        var_25 = wp::sub(var_24, var_sk);
        var_26 = wp::address(var_scratch, var_25);
        var_29 = wp::load(var_26, var_scratch, var_28);
        var_27 = wp::sub(var_29, var_u_here);
        var_30 = wp::mul(var_23, var_27);
        var_31 = wp::add(var_20, var_30);
    }
    var_32 = wp::where(var_21, var_31, var_20);
    // return q                                                                               <L 319>
    return var_32;
}


// /work/main/warpcrack/window/chebyshev.py:345
static void bead_chebyshev_pass_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::vec_t<4, wp::float32>> var_weights,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_n,
    wp::int32 var_m,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_bound,
    wp::float32 var_bound_scale,
    wp::float32 var_top_step)
{
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 3;
    wp::int32 var_5;
    wp::int32 var_6;
    wp::int32* var_7;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    wp::int32 var_12;
    wp::int32* var_13;
    wp::int32* var_14;
    wp::int32 var_15;
    wp::int32 var_16;
    wp::int32 var_17;
    wp::int32* var_18;
    const wp::int32 var_19 = 1;
    wp::int32 var_20;
    wp::int32 var_21;
    wp::int32* var_22;
    wp::range_t var_23;
    wp::int32 var_24;
    wp::int32 var_25;
    bool var_26;
    wp::int32* var_27;
    bool var_28;
    wp::int32 var_29;
    wp::int32* var_30;
    bool var_31;
    wp::int32 var_32;
    wp::int32 var_33;
    bool var_34;
    wp::int32* var_35;
    bool var_36;
    wp::int32 var_37;
    bool var_38;
    wp::int32* var_39;
    bool var_40;
    wp::int32 var_41;
    wp::int32* var_42;
    const wp::int32 var_43 = 0;
    bool var_44;
    wp::int32 var_45;
    wp::int32* var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    wp::int32* var_49;
    wp::range_t var_50;
    wp::int32 var_51;
    wp::int32 var_52;
    wp::int32 var_53;
    const wp::int32 var_54 = 0;
    bool var_55;
    wp::int32 var_56;
    wp::int32 var_57;
    wp::int32 var_58;
    wp::float32* var_59;
    wp::float32 var_60;
    const wp::int32 var_61 = 1;
    wp::float32 var_62;
    wp::vec_t<4, wp::float32>* var_63;
    wp::int32* var_64;
    wp::int32 var_65;
    wp::int32 var_66;
    wp::float32* var_67;
    wp::int32 var_68;
    wp::int32 var_69;
    wp::float32* var_70;
    wp::float32 var_71;
    const wp::int32 var_72 = 1;
    wp::vec_t<4, wp::float32> var_73;
    wp::int32 var_74;
    const wp::int32 var_75 = 1;
    wp::float32 var_76;
    const wp::int32 var_77 = 1;
    wp::float32 var_78;
    //---------
    // forward
    // def bead_chebyshev_pass(                                                               <L 346>
    // src = vector_section(n, base, section)                                                 <L 363>
    var_0 = vector_section_0(var_n, var_base, var_section);
    // prev = vector_section(n - 1, base, section)                                            <L 364>
    var_2 = wp::sub(var_n, var_1);
    var_3 = vector_section_0(var_2, var_base, var_section);
    // dst = (3 + n) * section                                                                <L 365>
    var_5 = wp::add(var_4, var_n);
    var_6 = wp::mul(var_5, var_section);
    // rows = w.rows                                                                          <L 366>
    var_7 = &((var_w).rows);
    var_9 = wp::load(var_7);
    var_8 = wp::copy(var_9);
    // sj = w.sj                                                                              <L 367>
    var_10 = &((var_w).sj);
    var_12 = wp::load(var_10);
    var_11 = wp::copy(var_12);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 368>
    var_13 = &((var_w).first);
    var_14 = &((var_lanes).lane_col);
    var_16 = wp::load(var_13);
    var_17 = wp::load(var_14);
    var_15 = wp::add(var_16, var_17);
    var_18 = &((var_w).last);
    var_21 = wp::load(var_18);
    var_20 = wp::add(var_21, var_19);
    var_22 = &((var_lanes).col_lanes);
    var_24 = wp::load(var_22);
    var_23 = wp::range(var_15, var_20, var_24);
    start_for_0:;
        if (iter_cmp(var_23) == 0) goto end_for_0;
        var_25 = wp::iter_next(var_23);
        // coupled = i >= w.lo and i <= w.hi                                                  <L 369>
        var_27 = &((var_w).lo);
        var_29 = wp::load(var_27);
        var_28 = (var_25 >= var_29);
        var_26 = var_28;
        if (var_26) {
            var_30 = &((var_w).hi);
            var_32 = wp::load(var_30);
            var_31 = (var_25 <= var_32);
            var_26 = var_26 && var_31;
        }
        // cb = column_start(w, i)                                                            <L 370>
        var_33 = column_start_0(var_w, var_25);
        // has_right = coupled and i < w.last                                                 <L 371>
        var_34 = var_26;
        if (var_34) {
            var_35 = &((var_w).last);
            var_37 = wp::load(var_35);
            var_36 = (var_25 < var_37);
            var_34 = var_34 && var_36;
        }
        // has_left = coupled and i > w.first                                                 <L 372>
        var_38 = var_26;
        if (var_38) {
            var_39 = &((var_w).first);
            var_41 = wp::load(var_39);
            var_40 = (var_25 > var_41);
            var_38 = var_38 && var_40;
        }
        // if lanes.lane_row == 0:                                                            <L 373>
        var_42 = &((var_lanes).lane_row);
        var_45 = wp::load(var_42);
        var_44 = (var_45 == var_43);
        if (var_44) {
            // held_rows_update(scratch, cb, rows, sj, n, m, prev, src, dst, bound, bound_scale, top_step)       <L 374>
            held_rows_update_0(var_scratch, var_33, var_8, var_11, var_n, var_m, var_3, var_0, var_6, var_bound, var_bound_scale, var_top_step);
        }
        // for j in range(lanes.lane_row, rows - 1, lanes.row_lanes):                         <L 375>
        var_46 = &((var_lanes).lane_row);
        var_48 = wp::sub(var_8, var_47);
        var_49 = &((var_lanes).row_lanes);
        var_51 = wp::load(var_46);
        var_52 = wp::load(var_49);
        var_50 = wp::range(var_51, var_48, var_52);
        start_for_2:;
            if (iter_cmp(var_50) == 0) goto end_for_2;
            var_53 = wp::iter_next(var_50);
            // if j == 0:                                                                     <L 376>
            var_55 = (var_53 == var_54);
            if (var_55) {
                // continue                                                                   <L 377>
                goto start_for_2;
            }
            // e = cb + j * sj                                                                <L 378>
            var_56 = wp::mul(var_53, var_11);
            var_57 = wp::add(var_33, var_56);
            // u_here = scratch[src + e]                                                      <L 379>
            var_58 = wp::add(var_0, var_57);
            var_59 = wp::address(var_scratch, var_58);
            var_62 = wp::load(var_59, var_scratch, var_61);
            var_60 = wp::copy(var_62);
            // q = scaled_rate(scratch, weights[e], src, e, w.sk, u_here, scratch[src + e + sj], scratch[src + e - sj],       <L 380>
            var_63 = wp::address(var_weights, var_57);
            var_64 = &((var_w).sk);
            var_65 = wp::add(var_0, var_57);
            var_66 = wp::add(var_65, var_11);
            var_67 = wp::address(var_scratch, var_66);
            var_68 = wp::add(var_0, var_57);
            var_69 = wp::sub(var_68, var_11);
            var_70 = wp::address(var_scratch, var_69);
            // has_left, has_right)                                                           <L 381>
            var_73 = wp::load(var_63, var_weights, var_72);
            var_74 = wp::load(var_64);
            var_76 = wp::load(var_67, var_scratch, var_75);
            var_78 = wp::load(var_70, var_scratch, var_77);
            var_71 = scaled_rate_0(var_scratch, var_73, var_0, var_57, var_74, var_60, var_76, var_78, var_38, var_34);
            // recurrence_update(scratch, e, n, m, u_here, q, prev, dst, bound, bound_scale)       <L 382>
            recurrence_update_0(var_scratch, var_57, var_n, var_m, var_60, var_71, var_3, var_6, var_bound, var_bound_scale);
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


// /work/main/warpcrack/window/chebyshev.py:439
static wp::float64 interpolated_peak_0(
    wp::float64 var_y0,
    wp::float64 var_d0,
    wp::float64 var_y1,
    wp::float64 var_d1,
    wp::float64 var_width,
    bool var_two_sided)
{
    //---------
    // primal vars
    wp::float64 var_0;
    wp::float64 var_1;
    wp::float64 var_2;
    wp::float64 var_3;
    wp::float64 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    bool var_19;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    bool var_26;
    const wp::int32 var_27 = 0;
    wp::float64 var_28;
    const wp::float32 var_29 = 2.0;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float64 var_32;
    wp::float64 var_33;
    wp::float64 var_34;
    wp::float64 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    wp::float64 var_40;
    bool var_41;
    wp::float64 var_42;
    bool var_43;
    wp::float64 var_44;
    bool var_45;
    wp::float64 var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    wp::float64 var_51;
    wp::float64 var_52;
    wp::float64 var_53;
    wp::float64 var_54;
    wp::float64 var_55;
    const wp::int32 var_56 = 1;
    wp::float64 var_57;
    const wp::float32 var_58 = 2.0;
    wp::float32 var_59;
    wp::float32 var_60;
    wp::float64 var_61;
    wp::float64 var_62;
    wp::float64 var_63;
    wp::float64 var_64;
    wp::float64 var_65;
    wp::float64 var_66;
    wp::float64 var_67;
    wp::float64 var_68;
    wp::float64 var_69;
    bool var_70;
    wp::float64 var_71;
    bool var_72;
    wp::float64 var_73;
    bool var_74;
    wp::float64 var_75;
    wp::float64 var_76;
    wp::float64 var_77;
    wp::float64 var_78;
    wp::float64 var_79;
    wp::float64 var_80;
    wp::float64 var_81;
    wp::float64 var_82;
    wp::float64 var_83;
    wp::float64 var_84;
    wp::float64 var_85;
    wp::float64 var_86;
    wp::float64 var_87;
    wp::float64 var_88;
    wp::float64 var_89;
    bool var_90;
    wp::float64 var_91;
    wp::float64 var_92;
    wp::float64 var_93;
    wp::float64 var_94;
    bool var_95;
    wp::float64 var_96;
    bool var_97;
    wp::float64 var_98;
    bool var_99;
    wp::float64 var_100;
    wp::float64 var_101;
    wp::float64 var_102;
    wp::float64 var_103;
    wp::float64 var_104;
    wp::float64 var_105;
    wp::float64 var_106;
    wp::float64 var_107;
    wp::float64 var_108;
    wp::float64 var_109;
    wp::float64 var_110;
    wp::float64 var_111;
    wp::float64 var_112;
    wp::float64 var_113;
    bool var_114;
    wp::float64 var_115;
    wp::float64 var_116;
    //---------
    // forward
    // def interpolated_peak(y0: wp.float64, d0: wp.float64, y1: wp.float64, d1: wp.float64, width: wp.float64,       <L 440>
    // c = width * d0                                                                         <L 444>
    var_0 = wp::mul(var_width, var_d0);
    // b = wp.float64(3.0) * (y1 - y0) - width * (wp.float64(2.0) * d0 + d1)                  <L 445>
    var_1 = 3.0;
    var_2 = wp::sub(var_y1, var_y0);
    var_3 = wp::mul(var_1, var_2);
    var_4 = 2.0;
    var_5 = wp::mul(var_4, var_d0);
    var_6 = wp::add(var_5, var_d1);
    var_7 = wp::mul(var_width, var_6);
    var_8 = wp::sub(var_3, var_7);
    // a = wp.float64(2.0) * (y0 - y1) + width * (d0 + d1)                                    <L 446>
    var_9 = 2.0;
    var_10 = wp::sub(var_y0, var_y1);
    var_11 = wp::mul(var_9, var_10);
    var_12 = wp::add(var_d0, var_d1);
    var_13 = wp::mul(var_width, var_12);
    var_14 = wp::add(var_11, var_13);
    // top = wp.max(y0, y1)                                                                   <L 447>
    var_15 = wp::max(var_y0, var_y1);
    // bottom = wp.min(y0, y1)                                                                <L 448>
    var_16 = wp::min(var_y0, var_y1);
    // if wp.abs(a) > wp.float64(1e-300):                                                     <L 450>
    var_17 = wp::abs(var_14);
    var_18 = 1e-300;
    var_19 = (var_17 > var_18);
    if (var_19) {
        // disc = b * b - wp.float64(3.0) * a * c                                             <L 451>
        var_20 = wp::mul(var_8, var_8);
        var_21 = 3.0;
        var_22 = wp::mul(var_21, var_14);
        var_23 = wp::mul(var_22, var_0);
        var_24 = wp::sub(var_20, var_23);
        // if disc >= wp.float64(0.0):                                                        <L 452>
        var_25 = 0.0;
        var_26 = (var_24 >= var_25);
        if (var_26) {
            // for sign in range(2):                                                          <L 453>
            // t = (-b + (wp.float64(2.0 * float(sign)) - wp.float64(1.0)) * wp.sqrt(disc)) / (wp.float64(3.0) * a)       <L 454>
            var_28 = wp::neg(var_8);
            var_30 = wp::float(var_27);
            var_31 = wp::mul(var_29, var_30);
            var_32 = wp::float64(var_31);
            var_33 = 1.0;
            var_34 = wp::sub(var_32, var_33);
            var_35 = wp::sqrt(var_24);
            var_36 = wp::mul(var_34, var_35);
            var_37 = wp::add(var_28, var_36);
            var_38 = 3.0;
            var_39 = wp::mul(var_38, var_14);
            var_40 = wp::div(var_37, var_39);
            // if t > wp.float64(0.0) and t < wp.float64(1.0):                                <L 455>
            var_42 = 0.0;
            var_43 = (var_40 > var_42);
            var_41 = var_43;
            if (var_41) {
                var_44 = 1.0;
                var_45 = (var_40 < var_44);
                var_41 = var_41 && var_45;
            }
            if (var_41) {
                // p = ((a * t + b) * t + c) * t + y0                                         <L 456>
                var_46 = wp::mul(var_14, var_40);
                var_47 = wp::add(var_46, var_8);
                var_48 = wp::mul(var_47, var_40);
                var_49 = wp::add(var_48, var_0);
                var_50 = wp::mul(var_49, var_40);
                var_51 = wp::add(var_50, var_y0);
                // top = wp.max(top, p)                                                       <L 457>
                var_52 = wp::max(var_15, var_51);
                // bottom = wp.min(bottom, p)                                                 <L 458>
                var_53 = wp::min(var_16, var_51);
            }
            var_54 = wp::where(var_41, var_52, var_15);
            var_55 = wp::where(var_41, var_53, var_16);
            // t = (-b + (wp.float64(2.0 * float(sign)) - wp.float64(1.0)) * wp.sqrt(disc)) / (wp.float64(3.0) * a)       <L 454>
            var_57 = wp::neg(var_8);
            var_59 = wp::float(var_56);
            var_60 = wp::mul(var_58, var_59);
            var_61 = wp::float64(var_60);
            var_62 = 1.0;
            var_63 = wp::sub(var_61, var_62);
            var_64 = wp::sqrt(var_24);
            var_65 = wp::mul(var_63, var_64);
            var_66 = wp::add(var_57, var_65);
            var_67 = 3.0;
            var_68 = wp::mul(var_67, var_14);
            var_69 = wp::div(var_66, var_68);
            // if t > wp.float64(0.0) and t < wp.float64(1.0):                                <L 455>
            var_71 = 0.0;
            var_72 = (var_69 > var_71);
            var_70 = var_72;
            if (var_70) {
                var_73 = 1.0;
                var_74 = (var_69 < var_73);
                var_70 = var_70 && var_74;
            }
            if (var_70) {
                // p = ((a * t + b) * t + c) * t + y0                                         <L 456>
                var_75 = wp::mul(var_14, var_69);
                var_76 = wp::add(var_75, var_8);
                var_77 = wp::mul(var_76, var_69);
                var_78 = wp::add(var_77, var_0);
                var_79 = wp::mul(var_78, var_69);
                var_80 = wp::add(var_79, var_y0);
                // top = wp.max(top, p)                                                       <L 457>
                var_81 = wp::max(var_54, var_80);
                // bottom = wp.min(bottom, p)                                                 <L 458>
                var_82 = wp::min(var_55, var_80);
            }
            var_83 = wp::where(var_70, var_81, var_54);
            var_84 = wp::where(var_70, var_82, var_55);
            var_85 = wp::where(var_70, var_80, var_51);
        }
        var_86 = wp::where(var_26, var_83, var_15);
        var_87 = wp::where(var_26, var_84, var_16);
    }
    else {
        // elif wp.abs(b) > wp.float64(1e-300):                                               <L 459>
        var_88 = wp::abs(var_8);
        var_89 = 1e-300;
        var_90 = (var_88 > var_89);
        if (var_90) {
            // t = -c / (wp.float64(2.0) * b)                                                 <L 460>
            var_91 = wp::neg(var_0);
            var_92 = 2.0;
            var_93 = wp::mul(var_92, var_8);
            var_94 = wp::div(var_91, var_93);
            // if t > wp.float64(0.0) and t < wp.float64(1.0):                                <L 461>
            var_96 = 0.0;
            var_97 = (var_94 > var_96);
            var_95 = var_97;
            if (var_95) {
                var_98 = 1.0;
                var_99 = (var_94 < var_98);
                var_95 = var_95 && var_99;
            }
            if (var_95) {
                // p = (b * t + c) * t + y0                                                   <L 462>
                var_100 = wp::mul(var_8, var_94);
                var_101 = wp::add(var_100, var_0);
                var_102 = wp::mul(var_101, var_94);
                var_103 = wp::add(var_102, var_y0);
                // top = wp.max(top, p)                                                       <L 463>
                var_104 = wp::max(var_15, var_103);
                // bottom = wp.min(bottom, p)                                                 <L 464>
                var_105 = wp::min(var_16, var_103);
            }
            var_106 = wp::where(var_95, var_104, var_15);
            var_107 = wp::where(var_95, var_105, var_16);
        }
        var_108 = wp::where(var_90, var_106, var_15);
        var_109 = wp::where(var_90, var_107, var_16);
    }
    var_110 = wp::where(var_19, var_86, var_108);
    var_111 = wp::where(var_19, var_87, var_109);
    var_112 = wp::where(var_19, var_69, var_94);
    var_113 = wp::where(var_19, var_85, var_103);
    // if two_sided:                                                                          <L 465>
    var_114 = wp::copy(var_two_sided);
    if (var_114) {
        // return wp.max(top, -bottom)                                                        <L 466>
        var_115 = wp::neg(var_111);
        var_116 = wp::max(var_110, var_115);
        return var_116;
    }
    // return top                                                                             <L 467>
    return var_110;
}


// /work/main/warpcrack/window/chebyshev.py:470
static wp::vec_t<25, wp::float64> sample_coefficients_0(
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    wp::int32 var_r,
    wp::int32 var_j,
    wp::int32 var_m)
{
    //---------
    // primal vars
    wp::vec_t<25, wp::float64> var_0;
    const wp::int32 var_1 = 0;
    bool var_2;
    wp::float64 var_3;
    const wp::int32 var_4 = 0;
    const wp::int32 var_5 = 1;
    wp::int32 var_6;
    wp::range_t var_7;
    wp::int32 var_8;
    wp::vec_t<8, wp::float64>* var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::float64 var_12;
    const wp::int32 var_13 = 2;
    wp::vec_t<8, wp::float64> var_14;
    //---------
    // forward
    // def sample_coefficients(samples: wp.array2d(dtype=sample_vector), r: int, j: int, m: int) -> term_vector:       <L 471>
    // c = term_vector()                                                                      <L 473>
    var_0 = wp::vec_t<25, wp::float64>();
    // if j == 0:                                                                             <L 474>
    var_2 = (var_j == var_1);
    if (var_2) {
        // c[0] = wp.float64(1.0)                                                             <L 475>
        var_3 = 1.0;
        wp::assign_inplace(var_0, var_4, var_3);
        // return c                                                                           <L 476>
        return var_0;
    }
    // for n in range(m + 1):                                                                 <L 477>
    var_6 = wp::add(var_m, var_5);
    var_7 = wp::range(var_6);
    start_for_1:;
        if (iter_cmp(var_7) == 0) goto end_for_1;
        var_8 = wp::iter_next(var_7);
        // c[n] = samples[r, n][j - 1]                                                        <L 478>
        var_9 = wp::address(var_samples, var_r, var_8);
        var_11 = wp::sub(var_j, var_10);
        var_14 = wp::load(var_9, var_samples, var_13);
        var_12 = wp::extract(var_14, var_11);
        wp::assign_inplace(var_0, var_8, var_12);
        goto start_for_1;
    end_for_1:;
    // return c                                                                               <L 479>
    return var_0;
}


// /work/main/warpcrack/window/chebyshev.py:385
static wp::vec_t<25, wp::float64> series_at_0(
    wp::float64 var_x,
    wp::int32 var_m)
{
    //---------
    // primal vars
    wp::vec_t<25, wp::float64> var_0;
    wp::float64 var_1;
    bool var_2;
    wp::float64 var_3;
    const wp::int32 var_4 = 0;
    wp::vec_t<25, wp::float64> var_5;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 0;
    const wp::int32 var_12 = -1;
    wp::range_t var_13;
    wp::int32 var_14;
    wp::float64 var_15;
    wp::float32 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    wp::float64 var_19;
    wp::float64 var_20;
    bool var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    wp::float64 var_26;
    wp::float64 var_27;
    wp::float64 var_28;
    wp::float64 var_29;
    wp::float64 var_30;
    wp::float64 var_31;
    const wp::int32 var_32 = 0;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::range_t var_36;
    wp::int32 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    wp::float64 var_40;
    wp::float64 var_41;
    //---------
    // forward
    // def series_at(x: wp.float64, m: int) -> term_vector:                                   <L 386>
    // c = term_vector()                                                                      <L 389>
    var_0 = wp::vec_t<25, wp::float64>();
    // if x <= wp.float64(1e-300):                                                            <L 390>
    var_1 = 1e-300;
    var_2 = (var_x <= var_1);
    if (var_2) {
        // c[0] = wp.float64(1.0)                                                             <L 391>
        var_3 = 1.0;
        wp::assign_inplace(var_0, var_4, var_3);
        // return c                                                                           <L 392>
        return var_0;
    }
    // ratios = term_vector()                                                                 <L 393>
    var_5 = wp::vec_t<25, wp::float64>();
    // q = wp.float64(0.0)                                                                    <L 394>
    var_6 = 0.0;
    // tail = wp.float64(0.0)                                                                 <L 395>
    var_7 = 0.0;
    // two_over_x = wp.float64(2.0) / x                                                       <L 396>
    var_8 = 2.0;
    var_9 = wp::div(var_8, var_x);
    // for k in range(_series_start(x, m), 0, -1):                                            <L 397>
    var_10 = _series_start_0(var_x, var_m);
    var_13 = wp::range(var_10, var_11, var_12);
    start_for_1:;
        if (iter_cmp(var_13) == 0) goto end_for_1;
        var_14 = wp::iter_next(var_13);
        // q = wp.float64(1.0) / (wp.float64(float(k)) * two_over_x + q)                      <L 398>
        var_15 = 1.0;
        var_16 = wp::float(var_14);
        var_17 = wp::float64(var_16);
        var_18 = wp::mul(var_17, var_9);
        var_19 = wp::add(var_18, var_6);
        var_20 = wp::div(var_15, var_19);
        // if k <= m:                                                                         <L 399>
        var_21 = (var_14 <= var_m);
        if (var_21) {
            // tail = q * (wp.float64(1.0) + tail)                                            <L 400>
            var_22 = 1.0;
            var_23 = wp::add(var_22, var_7);
            var_24 = wp::mul(var_20, var_23);
            // ratios[k] = q                                                                  <L 401>
            wp::assign_inplace(var_5, var_14, var_20);
        }
        var_25 = wp::where(var_21, var_24, var_7);
        wp::assign(var_6, var_20);
        wp::assign(var_7, var_25);
        goto start_for_1;
    end_for_1:;
    // f = wp.float64(1.0) / (wp.float64(1.0) + wp.float64(2.0) * tail)                       <L 402>
    var_26 = 1.0;
    var_27 = 1.0;
    var_28 = 2.0;
    var_29 = wp::mul(var_28, var_7);
    var_30 = wp::add(var_27, var_29);
    var_31 = wp::div(var_26, var_30);
    // c[0] = f                                                                               <L 403>
    wp::assign_inplace(var_0, var_32, var_31);
    // for n in range(1, m + 1):                                                              <L 404>
    var_34 = wp::add(var_m, var_33);
    var_36 = wp::range(var_35, var_34);
    start_for_3:;
        if (iter_cmp(var_36) == 0) goto end_for_3;
        var_37 = wp::iter_next(var_36);
        // f = f * ratios[n]                                                                  <L 405>
        var_38 = wp::extract(var_5, var_37);
        var_39 = wp::mul(var_31, var_38);
        // c[n] = wp.float64(2.0) * f                                                         <L 406>
        var_40 = 2.0;
        var_41 = wp::mul(var_40, var_39);
        wp::assign_inplace(var_0, var_37, var_41);
        wp::assign(var_31, var_39);
        goto start_for_3;
    end_for_3:;
    // return c                                                                               <L 407>
    return var_0;
}


// /work/main/warpcrack/window/chebyshev.py:410
static wp::float64 series_strain_0(
    wp::vec_t<25, wp::float64> var_c,
    wp::vec_t<25, wp::float64> var_strain_terms,
    wp::int32 var_m,
    bool var_two_sided)
{
    //---------
    // primal vars
    wp::float64 var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::range_t var_3;
    wp::int32 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    bool var_9;
    wp::float64 var_10;
    //---------
    // forward
    // def series_strain(c: term_vector, strain_terms: term_vector, m: int, two_sided: bool) -> wp.float64:       <L 411>
    // s = wp.float64(0.0)                                                                    <L 413>
    var_0 = 0.0;
    // for n in range(m + 1):                                                                 <L 414>
    var_2 = wp::add(var_m, var_1);
    var_3 = wp::range(var_2);
    start_for_0:;
        if (iter_cmp(var_3) == 0) goto end_for_0;
        var_4 = wp::iter_next(var_3);
        // s += c[n] * strain_terms[n]                                                        <L 415>
        var_5 = wp::extract(var_c, var_4);
        var_6 = wp::extract(var_strain_terms, var_4);
        var_7 = wp::mul(var_5, var_6);
        var_8 = wp::add(var_0, var_7);
        wp::assign(var_0, var_8);
        goto start_for_0;
    end_for_0:;
    // if two_sided:                                                                          <L 416>
    var_9 = wp::copy(var_two_sided);
    if (var_9) {
        // return wp.abs(s)                                                                   <L 417>
        var_10 = wp::abs(var_0);
        return var_10;
    }
    // return s                                                                               <L 418>
    return var_0;
}


// /work/main/warpcrack/window/chebyshev.py:421
static wp::float64 variation_bound_0(
    wp::vec_t<25, wp::float64> var_ca,
    wp::vec_t<25, wp::float64> var_cb,
    wp::float64 var_xa,
    wp::float64 var_xb,
    wp::vec_t<25, wp::float64> var_strain_terms,
    wp::int32 var_m,
    wp::float64 var_tolerance)
{
    //---------
    // primal vars
    wp::float64 var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::range_t var_3;
    wp::int32 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    bool var_11;
    const wp::int32 var_12 = 0;
    bool var_13;
    const wp::vec_t<25, wp::float64> var_14 = wp::initializer_array<25,wp::float64>{0.0, 1.5451272579925401, 4.561487437559762, 9.529040743110391, 16.516083627685727, 25.510193864887555, 36.507039088879154, 49.50515344009005, 64.50393648512302, 81.50310533722858, 100.50251243030772, 121.50207461475505, 144.5017421166902, 169.5014836527285, 196.50127875528526, 225.50111357449362, 256.50097846595634, 289.50086654585294, 324.500772793834, 361.50069347850314, 400.50062578029537, 441.5005675353946, 484.50051706185275, 529.5004730361429, 576.5004344042361};
    wp::float64 var_15;
    bool var_16;
    wp::float64 var_17;
    bool var_18;
    const wp::vec_t<25, wp::float64> var_19 = wp::initializer_array<25,wp::float64>{1.0, 0.43818394990106196, 0.23644543871981236, 0.15975740067900834, 0.12034066687956488, 0.09646094320085273, 0.08046831756998127, 0.06901604827194739, 0.060413470092869175, 0.05371570560711625, 0.048353671203246996, 0.04396428771368326, 0.040305057580016214, 0.037207870125995426, 0.03455252246219177, 0.03225079502444343, 0.0302364809419449, 0.028458925346307007, 0.026878713368031496, 0.02546471709604722, 0.02419202687346549, 0.02304047270977634, 0.021993548365099324, 0.021037615742851498, 0.0201613079485842};
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    wp::float64 var_26;
    wp::float64 var_27;
    wp::float64 var_28;
    wp::float64 var_29;
    wp::float64 var_30;
    wp::float64 var_31;
    wp::float64 var_32;
    wp::float64 var_33;
    wp::float64 var_34;
    wp::float64 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    wp::float64 var_40;
    //---------
    // forward
    // def variation_bound(ca: term_vector, cb: term_vector, xa: wp.float64, xb: wp.float64, strain_terms: term_vector,       <L 422>
    // bound = wp.float64(0.0)                                                                <L 427>
    var_0 = 0.0;
    // for n in range(m + 1):                                                                 <L 428>
    var_2 = wp::add(var_m, var_1);
    var_3 = wp::range(var_2);
    start_for_0:;
        if (iter_cmp(var_3) == 0) goto end_for_0;
        var_4 = wp::iter_next(var_3);
        // lo = wp.min(ca[n], cb[n])                                                          <L 429>
        var_5 = wp::extract(var_ca, var_4);
        var_6 = wp::extract(var_cb, var_4);
        var_7 = wp::min(var_5, var_6);
        // hi = wp.max(ca[n], cb[n])                                                          <L 430>
        var_8 = wp::extract(var_ca, var_4);
        var_9 = wp::extract(var_cb, var_4);
        var_10 = wp::max(var_8, var_9);
        // if n > 0 and PEAK_X[n] > xa and PEAK_X[n] < xb:                                    <L 431>
        var_13 = (var_4 > var_12);
        var_11 = var_13;
        if (var_11) {
            var_15 = wp::extract(var_14, var_4);
            var_16 = (var_15 > var_xa);
            var_11 = var_11 && var_16;
        }
        if (var_11) {
            var_17 = wp::extract(var_14, var_4);
            var_18 = (var_17 < var_xb);
            var_11 = var_11 && var_18;
        }
        if (var_11) {
            // hi = wp.max(hi, PEAK_C[n])                                                     <L 432>
            var_20 = wp::extract(var_19, var_4);
            var_21 = wp::max(var_10, var_20);
        }
        var_22 = wp::where(var_11, var_21, var_10);
        // variation = (hi - lo) + (hi - wp.max(ca[n], cb[n]))  # up to the peak and back       <L 433>
        var_23 = wp::sub(var_22, var_7);
        var_24 = wp::extract(var_ca, var_4);
        var_25 = wp::extract(var_cb, var_4);
        var_26 = wp::max(var_24, var_25);
        var_27 = wp::sub(var_22, var_26);
        var_28 = wp::add(var_23, var_27);
        // bound += ((wp.float64(1.0) + wp.float64(2.0) * tolerance) * variation + wp.float64(2.0) * tolerance) \       <L 434>
        var_29 = 1.0;
        var_30 = 2.0;
        var_31 = wp::mul(var_30, var_tolerance);
        var_32 = wp::add(var_29, var_31);
        var_33 = wp::mul(var_32, var_28);
        var_34 = 2.0;
        var_35 = wp::mul(var_34, var_tolerance);
        var_36 = wp::add(var_33, var_35);
        // * wp.abs(strain_terms[n])                                                          <L 435>
        var_37 = wp::extract(var_strain_terms, var_4);
        var_38 = wp::abs(var_37);
        var_39 = wp::mul(var_36, var_38);
        // bound += ((wp.float64(1.0) + wp.float64(2.0) * tolerance) * variation + wp.float64(2.0) * tolerance) \       <L 434>
        var_40 = wp::add(var_0, var_39);
        wp::assign(var_0, var_40);
        goto start_for_0;
    end_for_0:;
    // return bound                                                                           <L 436>
    return var_0;
}


// /work/main/warpcrack/window/chebyshev.py:482
static wp::vec_t<2, wp::float32> first_crossing_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    wp::int32 var_r,
    wp::int32 var_a,
    wp::int32 var_b,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_m,
    wp::float64 var_z,
    bool var_two_sided,
    wp::float64 var_s0,
    wp::float64 var_critical,
    wp::float64 var_threshold,
    wp::float64 var_inv_spacing,
    wp::float64 var_resolution,
    wp::float64 var_tolerance)
{
    //---------
    // primal vars
    wp::vec_t<25, wp::float64> var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::range_t var_3;
    wp::int32 var_4;
    wp::int32 var_5;
    wp::int32 var_6;
    wp::float32* var_7;
    wp::int32 var_8;
    wp::float32* var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 1;
    wp::float32 var_12;
    const wp::int32 var_13 = 1;
    wp::float32 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::vec_t<8, wp::float64> var_17;
    wp::vec_t<8, wp::float64> var_18;
    wp::float64 var_19;
    const wp::int32 var_20 = 1;
    wp::int32 var_21;
    wp::range_t var_22;
    wp::int32 var_23;
    wp::float64 var_24;
    const wp::int32 var_25 = 1;
    bool var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    wp::float64 var_29;
    wp::float64 var_30;
    wp::float64 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    bool var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    wp::float64 var_40;
    wp::float64 var_41;
    wp::float64 var_42;
    wp::float64 var_43;
    wp::float64 var_44;
    wp::float64 var_45;
    wp::float64 var_46;
    const wp::int32 var_47 = 0;
    bool var_48;
    const wp::int32 var_49 = 0;
    wp::float64 var_50;
    wp::float64 var_51;
    wp::float64 var_52;
    wp::float64 var_53;
    wp::float64 var_54;
    wp::float64 var_55;
    wp::vec_t<8, wp::float64>* var_56;
    wp::float64 var_57;
    wp::vec_t<8, wp::float64> var_58;
    const wp::int32 var_59 = 2;
    wp::vec_t<8, wp::float64> var_60;
    wp::vec_t<8, wp::float64> var_61;
    wp::vec_t<8, wp::float64>* var_62;
    wp::vec_t<8, wp::float64> var_63;
    const wp::int32 var_64 = 2;
    wp::vec_t<8, wp::float64> var_65;
    wp::vec_t<8, wp::float64> var_66;
    wp::float64 var_67;
    wp::float64 var_68;
    wp::float64 var_69;
    wp::float64 var_70;
    wp::float64 var_71;
    wp::float64 var_72;
    wp::float64 var_73;
    wp::float64 var_74;
    wp::float64 var_75;
    wp::float64 var_76;
    wp::float64 var_77;
    wp::float64 var_78;
    const wp::int32 var_79 = 0;
    wp::float64 var_80;
    bool var_81;
    wp::float32 var_82;
    const wp::int32 var_83 = 8;
    wp::float32 var_84;
    wp::float32 var_85;
    wp::float64 var_86;
    const wp::int32 var_87 = 1;
    wp::int32 var_88;
    wp::float32 var_89;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::float64 var_92;
    wp::float64 var_93;
    wp::float64 var_94;
    wp::float64 var_95;
    wp::float64 var_96;
    bool var_97;
    wp::float64 var_98;
    wp::float64 var_99;
    wp::float64 var_100;
    wp::float64 var_101;
    wp::float64 var_102;
    wp::float64 var_103;
    wp::float64 var_104;
    bool var_105;
    bool var_106;
    bool var_107;
    wp::float64 var_108;
    wp::float64 var_109;
    wp::float64 var_110;
    wp::float64 var_111;
    bool var_112;
    bool var_113;
    wp::float64 var_114;
    wp::float64 var_115;
    wp::float64 var_116;
    wp::float64 var_117;
    bool var_118;
    wp::vec_t<25, wp::float64> var_119;
    wp::float64 var_120;
    wp::int32 var_121;
    wp::int32 var_122;
    bool var_123;
    wp::float64 var_124;
    bool var_125;
    bool var_126;
    wp::float64 var_127;
    wp::float64 var_128;
    wp::float64 var_129;
    wp::vec_t<25, wp::float64> var_130;
    wp::float64 var_131;
    bool var_132;
    bool var_133;
    wp::float64 var_134;
    bool var_135;
    wp::float64 var_136;
    wp::float64 var_137;
    wp::float64 var_138;
    wp::float64 var_139;
    bool var_140;
    bool var_141;
    bool var_142;
    wp::float64 var_143;
    bool var_144;
    wp::float64 var_145;
    wp::float64 var_146;
    wp::float64 var_147;
    wp::float64 var_148;
    bool var_149;
    wp::float64 var_150;
    wp::vec_t<25, wp::float64> var_151;
    wp::float64 var_152;
    wp::float64 var_153;
    wp::float64 var_154;
    wp::float64 var_155;
    wp::float64 var_156;
    wp::float64 var_157;
    wp::vec_t<25, wp::float64> var_158;
    wp::float64 var_159;
    wp::float64 var_160;
    wp::float64 var_161;
    wp::float64 var_162;
    wp::float64 var_163;
    wp::float64 var_164;
    wp::float64 var_165;
    wp::vec_t<25, wp::float64> var_166;
    wp::float64 var_167;
    wp::float64 var_168;
    wp::float64 var_169;
    wp::float64 var_170;
    wp::float64 var_171;
    wp::float64 var_172;
    wp::float64 var_173;
    wp::vec_t<25, wp::float64> var_174;
    wp::float64 var_175;
    wp::float64 var_176;
    wp::float64 var_177;
    wp::float64 var_178;
    wp::float64 var_179;
    wp::float64 var_180;
    wp::float64 var_181;
    wp::float64 var_182;
    wp::float64 var_183;
    wp::float64 var_184;
    wp::float64 var_185;
    wp::float64 var_186;
    wp::float64 var_187;
    const wp::int32 var_188 = 1;
    wp::float64 var_189;
    bool var_190;
    wp::float32 var_191;
    wp::float32 var_192;
    wp::float32 var_193;
    wp::float64 var_194;
    const wp::int32 var_195 = 1;
    wp::int32 var_196;
    wp::float32 var_197;
    wp::float32 var_198;
    wp::float32 var_199;
    wp::float64 var_200;
    wp::float64 var_201;
    wp::float64 var_202;
    wp::float64 var_203;
    wp::float64 var_204;
    bool var_205;
    wp::float64 var_206;
    wp::float64 var_207;
    wp::float64 var_208;
    wp::float64 var_209;
    wp::float64 var_210;
    wp::float64 var_211;
    wp::float64 var_212;
    bool var_213;
    bool var_214;
    bool var_215;
    wp::float64 var_216;
    wp::float64 var_217;
    wp::float64 var_218;
    wp::float64 var_219;
    bool var_220;
    bool var_221;
    wp::float64 var_222;
    wp::float64 var_223;
    wp::float64 var_224;
    wp::float64 var_225;
    bool var_226;
    wp::vec_t<25, wp::float64> var_227;
    wp::float64 var_228;
    wp::int32 var_229;
    wp::int32 var_230;
    bool var_231;
    wp::float64 var_232;
    bool var_233;
    bool var_234;
    wp::float64 var_235;
    wp::float64 var_236;
    wp::float64 var_237;
    wp::vec_t<25, wp::float64> var_238;
    wp::float64 var_239;
    bool var_240;
    bool var_241;
    wp::float64 var_242;
    bool var_243;
    wp::float64 var_244;
    wp::float64 var_245;
    wp::float64 var_246;
    wp::float64 var_247;
    bool var_248;
    bool var_249;
    bool var_250;
    wp::float64 var_251;
    bool var_252;
    wp::float64 var_253;
    wp::float64 var_254;
    wp::float64 var_255;
    wp::float64 var_256;
    bool var_257;
    wp::float64 var_258;
    wp::vec_t<25, wp::float64> var_259;
    wp::float64 var_260;
    wp::float64 var_261;
    wp::float64 var_262;
    wp::float64 var_263;
    wp::float64 var_264;
    wp::float64 var_265;
    wp::vec_t<25, wp::float64> var_266;
    wp::float64 var_267;
    wp::float64 var_268;
    wp::float64 var_269;
    wp::float64 var_270;
    wp::float64 var_271;
    wp::float64 var_272;
    wp::float64 var_273;
    wp::vec_t<25, wp::float64> var_274;
    wp::float64 var_275;
    wp::float64 var_276;
    wp::float64 var_277;
    wp::float64 var_278;
    wp::float64 var_279;
    wp::float64 var_280;
    wp::float64 var_281;
    wp::vec_t<25, wp::float64> var_282;
    wp::float64 var_283;
    wp::float64 var_284;
    wp::vec_t<25, wp::float64> var_285;
    wp::float64 var_286;
    wp::vec_t<25, wp::float64> var_287;
    wp::float64 var_288;
    wp::int32 var_289;
    wp::float64 var_290;
    wp::float64 var_291;
    wp::float64 var_292;
    wp::float64 var_293;
    wp::vec_t<25, wp::float64> var_294;
    wp::float64 var_295;
    wp::int32 var_296;
    wp::float64 var_297;
    wp::float64 var_298;
    wp::float64 var_299;
    wp::float64 var_300;
    wp::float64 var_301;
    wp::float64 var_302;
    wp::float64 var_303;
    wp::float64 var_304;
    wp::float64 var_305;
    wp::float64 var_306;
    wp::float64 var_307;
    wp::float64 var_308;
    wp::float64 var_309;
    wp::float64 var_310;
    wp::float64 var_311;
    wp::float64 var_312;
    wp::vec_t<25, wp::float64> var_313;
    wp::float64 var_314;
    wp::int32 var_315;
    const wp::int32 var_316 = 2;
    wp::float64 var_317;
    bool var_318;
    wp::float32 var_319;
    wp::float32 var_320;
    wp::float32 var_321;
    wp::float64 var_322;
    const wp::int32 var_323 = 1;
    wp::int32 var_324;
    wp::float32 var_325;
    wp::float32 var_326;
    wp::float32 var_327;
    wp::float64 var_328;
    wp::float64 var_329;
    wp::float64 var_330;
    wp::float64 var_331;
    wp::float64 var_332;
    bool var_333;
    wp::float64 var_334;
    wp::float64 var_335;
    wp::float64 var_336;
    wp::float64 var_337;
    wp::float64 var_338;
    wp::float64 var_339;
    wp::float64 var_340;
    bool var_341;
    bool var_342;
    bool var_343;
    wp::float64 var_344;
    wp::float64 var_345;
    wp::float64 var_346;
    wp::float64 var_347;
    bool var_348;
    bool var_349;
    wp::float64 var_350;
    wp::float64 var_351;
    wp::float64 var_352;
    wp::float64 var_353;
    bool var_354;
    wp::vec_t<25, wp::float64> var_355;
    wp::float64 var_356;
    wp::int32 var_357;
    wp::int32 var_358;
    bool var_359;
    wp::float64 var_360;
    bool var_361;
    bool var_362;
    wp::float64 var_363;
    wp::float64 var_364;
    wp::float64 var_365;
    wp::vec_t<25, wp::float64> var_366;
    wp::float64 var_367;
    bool var_368;
    bool var_369;
    wp::float64 var_370;
    bool var_371;
    wp::float64 var_372;
    wp::float64 var_373;
    wp::float64 var_374;
    wp::float64 var_375;
    bool var_376;
    bool var_377;
    bool var_378;
    wp::float64 var_379;
    bool var_380;
    wp::float64 var_381;
    wp::float64 var_382;
    wp::float64 var_383;
    wp::float64 var_384;
    bool var_385;
    wp::float64 var_386;
    wp::vec_t<25, wp::float64> var_387;
    wp::float64 var_388;
    wp::float64 var_389;
    wp::float64 var_390;
    wp::float64 var_391;
    wp::float64 var_392;
    wp::float64 var_393;
    wp::vec_t<25, wp::float64> var_394;
    wp::float64 var_395;
    wp::float64 var_396;
    wp::float64 var_397;
    wp::float64 var_398;
    wp::float64 var_399;
    wp::float64 var_400;
    wp::float64 var_401;
    wp::vec_t<25, wp::float64> var_402;
    wp::float64 var_403;
    wp::float64 var_404;
    wp::float64 var_405;
    wp::float64 var_406;
    wp::float64 var_407;
    wp::float64 var_408;
    wp::float64 var_409;
    wp::vec_t<25, wp::float64> var_410;
    wp::float64 var_411;
    wp::float64 var_412;
    wp::vec_t<25, wp::float64> var_413;
    wp::float64 var_414;
    wp::vec_t<25, wp::float64> var_415;
    wp::float64 var_416;
    wp::int32 var_417;
    wp::float64 var_418;
    wp::float64 var_419;
    wp::float64 var_420;
    wp::float64 var_421;
    wp::vec_t<25, wp::float64> var_422;
    wp::float64 var_423;
    wp::int32 var_424;
    wp::float64 var_425;
    wp::float64 var_426;
    wp::float64 var_427;
    wp::float64 var_428;
    wp::float64 var_429;
    wp::float64 var_430;
    wp::float64 var_431;
    wp::float64 var_432;
    wp::float64 var_433;
    wp::float64 var_434;
    wp::float64 var_435;
    wp::float64 var_436;
    wp::float64 var_437;
    wp::float64 var_438;
    wp::float64 var_439;
    wp::float64 var_440;
    wp::vec_t<25, wp::float64> var_441;
    wp::float64 var_442;
    wp::int32 var_443;
    const wp::int32 var_444 = 3;
    wp::float64 var_445;
    bool var_446;
    wp::float32 var_447;
    wp::float32 var_448;
    wp::float32 var_449;
    wp::float64 var_450;
    const wp::int32 var_451 = 1;
    wp::int32 var_452;
    wp::float32 var_453;
    wp::float32 var_454;
    wp::float32 var_455;
    wp::float64 var_456;
    wp::float64 var_457;
    wp::float64 var_458;
    wp::float64 var_459;
    wp::float64 var_460;
    bool var_461;
    wp::float64 var_462;
    wp::float64 var_463;
    wp::float64 var_464;
    wp::float64 var_465;
    wp::float64 var_466;
    wp::float64 var_467;
    wp::float64 var_468;
    bool var_469;
    bool var_470;
    bool var_471;
    wp::float64 var_472;
    wp::float64 var_473;
    wp::float64 var_474;
    wp::float64 var_475;
    bool var_476;
    bool var_477;
    wp::float64 var_478;
    wp::float64 var_479;
    wp::float64 var_480;
    wp::float64 var_481;
    bool var_482;
    wp::vec_t<25, wp::float64> var_483;
    wp::float64 var_484;
    wp::int32 var_485;
    wp::int32 var_486;
    bool var_487;
    wp::float64 var_488;
    bool var_489;
    bool var_490;
    wp::float64 var_491;
    wp::float64 var_492;
    wp::float64 var_493;
    wp::vec_t<25, wp::float64> var_494;
    wp::float64 var_495;
    bool var_496;
    bool var_497;
    wp::float64 var_498;
    bool var_499;
    wp::float64 var_500;
    wp::float64 var_501;
    wp::float64 var_502;
    wp::float64 var_503;
    bool var_504;
    bool var_505;
    bool var_506;
    wp::float64 var_507;
    bool var_508;
    wp::float64 var_509;
    wp::float64 var_510;
    wp::float64 var_511;
    wp::float64 var_512;
    bool var_513;
    wp::float64 var_514;
    wp::vec_t<25, wp::float64> var_515;
    wp::float64 var_516;
    wp::float64 var_517;
    wp::float64 var_518;
    wp::float64 var_519;
    wp::float64 var_520;
    wp::float64 var_521;
    wp::vec_t<25, wp::float64> var_522;
    wp::float64 var_523;
    wp::float64 var_524;
    wp::float64 var_525;
    wp::float64 var_526;
    wp::float64 var_527;
    wp::float64 var_528;
    wp::float64 var_529;
    wp::vec_t<25, wp::float64> var_530;
    wp::float64 var_531;
    wp::float64 var_532;
    wp::float64 var_533;
    wp::float64 var_534;
    wp::float64 var_535;
    wp::float64 var_536;
    wp::float64 var_537;
    wp::vec_t<25, wp::float64> var_538;
    wp::float64 var_539;
    wp::float64 var_540;
    wp::vec_t<25, wp::float64> var_541;
    wp::float64 var_542;
    wp::vec_t<25, wp::float64> var_543;
    wp::float64 var_544;
    wp::int32 var_545;
    wp::float64 var_546;
    wp::float64 var_547;
    wp::float64 var_548;
    wp::float64 var_549;
    wp::vec_t<25, wp::float64> var_550;
    wp::float64 var_551;
    wp::int32 var_552;
    wp::float64 var_553;
    wp::float64 var_554;
    wp::float64 var_555;
    wp::float64 var_556;
    wp::float64 var_557;
    wp::float64 var_558;
    wp::float64 var_559;
    wp::float64 var_560;
    wp::float64 var_561;
    wp::float64 var_562;
    wp::float64 var_563;
    wp::float64 var_564;
    wp::float64 var_565;
    wp::float64 var_566;
    wp::float64 var_567;
    wp::float64 var_568;
    wp::vec_t<25, wp::float64> var_569;
    wp::float64 var_570;
    wp::int32 var_571;
    const wp::int32 var_572 = 4;
    wp::float64 var_573;
    bool var_574;
    wp::float32 var_575;
    wp::float32 var_576;
    wp::float32 var_577;
    wp::float64 var_578;
    const wp::int32 var_579 = 1;
    wp::int32 var_580;
    wp::float32 var_581;
    wp::float32 var_582;
    wp::float32 var_583;
    wp::float64 var_584;
    wp::float64 var_585;
    wp::float64 var_586;
    wp::float64 var_587;
    wp::float64 var_588;
    bool var_589;
    wp::float64 var_590;
    wp::float64 var_591;
    wp::float64 var_592;
    wp::float64 var_593;
    wp::float64 var_594;
    wp::float64 var_595;
    wp::float64 var_596;
    bool var_597;
    bool var_598;
    bool var_599;
    wp::float64 var_600;
    wp::float64 var_601;
    wp::float64 var_602;
    wp::float64 var_603;
    bool var_604;
    bool var_605;
    wp::float64 var_606;
    wp::float64 var_607;
    wp::float64 var_608;
    wp::float64 var_609;
    bool var_610;
    wp::vec_t<25, wp::float64> var_611;
    wp::float64 var_612;
    wp::int32 var_613;
    wp::int32 var_614;
    bool var_615;
    wp::float64 var_616;
    bool var_617;
    bool var_618;
    wp::float64 var_619;
    wp::float64 var_620;
    wp::float64 var_621;
    wp::vec_t<25, wp::float64> var_622;
    wp::float64 var_623;
    bool var_624;
    bool var_625;
    wp::float64 var_626;
    bool var_627;
    wp::float64 var_628;
    wp::float64 var_629;
    wp::float64 var_630;
    wp::float64 var_631;
    bool var_632;
    bool var_633;
    bool var_634;
    wp::float64 var_635;
    bool var_636;
    wp::float64 var_637;
    wp::float64 var_638;
    wp::float64 var_639;
    wp::float64 var_640;
    bool var_641;
    wp::float64 var_642;
    wp::vec_t<25, wp::float64> var_643;
    wp::float64 var_644;
    wp::float64 var_645;
    wp::float64 var_646;
    wp::float64 var_647;
    wp::float64 var_648;
    wp::float64 var_649;
    wp::vec_t<25, wp::float64> var_650;
    wp::float64 var_651;
    wp::float64 var_652;
    wp::float64 var_653;
    wp::float64 var_654;
    wp::float64 var_655;
    wp::float64 var_656;
    wp::float64 var_657;
    wp::vec_t<25, wp::float64> var_658;
    wp::float64 var_659;
    wp::float64 var_660;
    wp::float64 var_661;
    wp::float64 var_662;
    wp::float64 var_663;
    wp::float64 var_664;
    wp::float64 var_665;
    wp::vec_t<25, wp::float64> var_666;
    wp::float64 var_667;
    wp::float64 var_668;
    wp::vec_t<25, wp::float64> var_669;
    wp::float64 var_670;
    wp::vec_t<25, wp::float64> var_671;
    wp::float64 var_672;
    wp::int32 var_673;
    wp::float64 var_674;
    wp::float64 var_675;
    wp::float64 var_676;
    wp::float64 var_677;
    wp::vec_t<25, wp::float64> var_678;
    wp::float64 var_679;
    wp::int32 var_680;
    wp::float64 var_681;
    wp::float64 var_682;
    wp::float64 var_683;
    wp::float64 var_684;
    wp::float64 var_685;
    wp::float64 var_686;
    wp::float64 var_687;
    wp::float64 var_688;
    wp::float64 var_689;
    wp::float64 var_690;
    wp::float64 var_691;
    wp::float64 var_692;
    wp::float64 var_693;
    wp::float64 var_694;
    wp::float64 var_695;
    wp::float64 var_696;
    wp::vec_t<25, wp::float64> var_697;
    wp::float64 var_698;
    wp::int32 var_699;
    const wp::int32 var_700 = 5;
    wp::float64 var_701;
    bool var_702;
    wp::float32 var_703;
    wp::float32 var_704;
    wp::float32 var_705;
    wp::float64 var_706;
    const wp::int32 var_707 = 1;
    wp::int32 var_708;
    wp::float32 var_709;
    wp::float32 var_710;
    wp::float32 var_711;
    wp::float64 var_712;
    wp::float64 var_713;
    wp::float64 var_714;
    wp::float64 var_715;
    wp::float64 var_716;
    bool var_717;
    wp::float64 var_718;
    wp::float64 var_719;
    wp::float64 var_720;
    wp::float64 var_721;
    wp::float64 var_722;
    wp::float64 var_723;
    wp::float64 var_724;
    bool var_725;
    bool var_726;
    bool var_727;
    wp::float64 var_728;
    wp::float64 var_729;
    wp::float64 var_730;
    wp::float64 var_731;
    bool var_732;
    bool var_733;
    wp::float64 var_734;
    wp::float64 var_735;
    wp::float64 var_736;
    wp::float64 var_737;
    bool var_738;
    wp::vec_t<25, wp::float64> var_739;
    wp::float64 var_740;
    wp::int32 var_741;
    wp::int32 var_742;
    bool var_743;
    wp::float64 var_744;
    bool var_745;
    bool var_746;
    wp::float64 var_747;
    wp::float64 var_748;
    wp::float64 var_749;
    wp::vec_t<25, wp::float64> var_750;
    wp::float64 var_751;
    bool var_752;
    bool var_753;
    wp::float64 var_754;
    bool var_755;
    wp::float64 var_756;
    wp::float64 var_757;
    wp::float64 var_758;
    wp::float64 var_759;
    bool var_760;
    bool var_761;
    bool var_762;
    wp::float64 var_763;
    bool var_764;
    wp::float64 var_765;
    wp::float64 var_766;
    wp::float64 var_767;
    wp::float64 var_768;
    bool var_769;
    wp::float64 var_770;
    wp::vec_t<25, wp::float64> var_771;
    wp::float64 var_772;
    wp::float64 var_773;
    wp::float64 var_774;
    wp::float64 var_775;
    wp::float64 var_776;
    wp::float64 var_777;
    wp::vec_t<25, wp::float64> var_778;
    wp::float64 var_779;
    wp::float64 var_780;
    wp::float64 var_781;
    wp::float64 var_782;
    wp::float64 var_783;
    wp::float64 var_784;
    wp::float64 var_785;
    wp::vec_t<25, wp::float64> var_786;
    wp::float64 var_787;
    wp::float64 var_788;
    wp::float64 var_789;
    wp::float64 var_790;
    wp::float64 var_791;
    wp::float64 var_792;
    wp::float64 var_793;
    wp::vec_t<25, wp::float64> var_794;
    wp::float64 var_795;
    wp::float64 var_796;
    wp::vec_t<25, wp::float64> var_797;
    wp::float64 var_798;
    wp::vec_t<25, wp::float64> var_799;
    wp::float64 var_800;
    wp::int32 var_801;
    wp::float64 var_802;
    wp::float64 var_803;
    wp::float64 var_804;
    wp::float64 var_805;
    wp::vec_t<25, wp::float64> var_806;
    wp::float64 var_807;
    wp::int32 var_808;
    wp::float64 var_809;
    wp::float64 var_810;
    wp::float64 var_811;
    wp::float64 var_812;
    wp::float64 var_813;
    wp::float64 var_814;
    wp::float64 var_815;
    wp::float64 var_816;
    wp::float64 var_817;
    wp::float64 var_818;
    wp::float64 var_819;
    wp::float64 var_820;
    wp::float64 var_821;
    wp::float64 var_822;
    wp::float64 var_823;
    wp::float64 var_824;
    wp::vec_t<25, wp::float64> var_825;
    wp::float64 var_826;
    wp::int32 var_827;
    const wp::int32 var_828 = 6;
    wp::float64 var_829;
    bool var_830;
    wp::float32 var_831;
    wp::float32 var_832;
    wp::float32 var_833;
    wp::float64 var_834;
    const wp::int32 var_835 = 1;
    wp::int32 var_836;
    wp::float32 var_837;
    wp::float32 var_838;
    wp::float32 var_839;
    wp::float64 var_840;
    wp::float64 var_841;
    wp::float64 var_842;
    wp::float64 var_843;
    wp::float64 var_844;
    bool var_845;
    wp::float64 var_846;
    wp::float64 var_847;
    wp::float64 var_848;
    wp::float64 var_849;
    wp::float64 var_850;
    wp::float64 var_851;
    wp::float64 var_852;
    bool var_853;
    bool var_854;
    bool var_855;
    wp::float64 var_856;
    wp::float64 var_857;
    wp::float64 var_858;
    wp::float64 var_859;
    bool var_860;
    bool var_861;
    wp::float64 var_862;
    wp::float64 var_863;
    wp::float64 var_864;
    wp::float64 var_865;
    bool var_866;
    wp::vec_t<25, wp::float64> var_867;
    wp::float64 var_868;
    wp::int32 var_869;
    wp::int32 var_870;
    bool var_871;
    wp::float64 var_872;
    bool var_873;
    bool var_874;
    wp::float64 var_875;
    wp::float64 var_876;
    wp::float64 var_877;
    wp::vec_t<25, wp::float64> var_878;
    wp::float64 var_879;
    bool var_880;
    bool var_881;
    wp::float64 var_882;
    bool var_883;
    wp::float64 var_884;
    wp::float64 var_885;
    wp::float64 var_886;
    wp::float64 var_887;
    bool var_888;
    bool var_889;
    bool var_890;
    wp::float64 var_891;
    bool var_892;
    wp::float64 var_893;
    wp::float64 var_894;
    wp::float64 var_895;
    wp::float64 var_896;
    bool var_897;
    wp::float64 var_898;
    wp::vec_t<25, wp::float64> var_899;
    wp::float64 var_900;
    wp::float64 var_901;
    wp::float64 var_902;
    wp::float64 var_903;
    wp::float64 var_904;
    wp::float64 var_905;
    wp::vec_t<25, wp::float64> var_906;
    wp::float64 var_907;
    wp::float64 var_908;
    wp::float64 var_909;
    wp::float64 var_910;
    wp::float64 var_911;
    wp::float64 var_912;
    wp::float64 var_913;
    wp::vec_t<25, wp::float64> var_914;
    wp::float64 var_915;
    wp::float64 var_916;
    wp::float64 var_917;
    wp::float64 var_918;
    wp::float64 var_919;
    wp::float64 var_920;
    wp::float64 var_921;
    wp::vec_t<25, wp::float64> var_922;
    wp::float64 var_923;
    wp::float64 var_924;
    wp::vec_t<25, wp::float64> var_925;
    wp::float64 var_926;
    wp::vec_t<25, wp::float64> var_927;
    wp::float64 var_928;
    wp::int32 var_929;
    wp::float64 var_930;
    wp::float64 var_931;
    wp::float64 var_932;
    wp::float64 var_933;
    wp::vec_t<25, wp::float64> var_934;
    wp::float64 var_935;
    wp::int32 var_936;
    wp::float64 var_937;
    wp::float64 var_938;
    wp::float64 var_939;
    wp::float64 var_940;
    wp::float64 var_941;
    wp::float64 var_942;
    wp::float64 var_943;
    wp::float64 var_944;
    wp::float64 var_945;
    wp::float64 var_946;
    wp::float64 var_947;
    wp::float64 var_948;
    wp::float64 var_949;
    wp::float64 var_950;
    wp::float64 var_951;
    wp::float64 var_952;
    wp::vec_t<25, wp::float64> var_953;
    wp::float64 var_954;
    wp::int32 var_955;
    const wp::int32 var_956 = 7;
    wp::float64 var_957;
    bool var_958;
    wp::float32 var_959;
    wp::float32 var_960;
    wp::float32 var_961;
    wp::float64 var_962;
    const wp::int32 var_963 = 1;
    wp::int32 var_964;
    wp::float32 var_965;
    wp::float32 var_966;
    wp::float32 var_967;
    wp::float64 var_968;
    wp::float64 var_969;
    wp::float64 var_970;
    wp::float64 var_971;
    wp::float64 var_972;
    bool var_973;
    wp::float64 var_974;
    wp::float64 var_975;
    wp::float64 var_976;
    wp::float64 var_977;
    wp::float64 var_978;
    wp::float64 var_979;
    wp::float64 var_980;
    bool var_981;
    bool var_982;
    bool var_983;
    wp::float64 var_984;
    wp::float64 var_985;
    wp::float64 var_986;
    wp::float64 var_987;
    bool var_988;
    bool var_989;
    wp::float64 var_990;
    wp::float64 var_991;
    wp::float64 var_992;
    wp::float64 var_993;
    bool var_994;
    wp::vec_t<25, wp::float64> var_995;
    wp::float64 var_996;
    wp::int32 var_997;
    wp::int32 var_998;
    bool var_999;
    wp::float64 var_1000;
    bool var_1001;
    bool var_1002;
    wp::float64 var_1003;
    wp::float64 var_1004;
    wp::float64 var_1005;
    wp::vec_t<25, wp::float64> var_1006;
    wp::float64 var_1007;
    bool var_1008;
    bool var_1009;
    wp::float64 var_1010;
    bool var_1011;
    wp::float64 var_1012;
    wp::float64 var_1013;
    wp::float64 var_1014;
    wp::float64 var_1015;
    bool var_1016;
    bool var_1017;
    bool var_1018;
    wp::float64 var_1019;
    bool var_1020;
    wp::float64 var_1021;
    wp::float64 var_1022;
    wp::float64 var_1023;
    wp::float64 var_1024;
    bool var_1025;
    wp::float64 var_1026;
    wp::vec_t<25, wp::float64> var_1027;
    wp::float64 var_1028;
    wp::float64 var_1029;
    wp::float64 var_1030;
    wp::float64 var_1031;
    wp::float64 var_1032;
    wp::float64 var_1033;
    wp::vec_t<25, wp::float64> var_1034;
    wp::float64 var_1035;
    wp::float64 var_1036;
    wp::float64 var_1037;
    wp::float64 var_1038;
    wp::float64 var_1039;
    wp::float64 var_1040;
    wp::float64 var_1041;
    wp::vec_t<25, wp::float64> var_1042;
    wp::float64 var_1043;
    wp::float64 var_1044;
    wp::float64 var_1045;
    wp::float64 var_1046;
    wp::float64 var_1047;
    wp::float64 var_1048;
    wp::float64 var_1049;
    wp::vec_t<25, wp::float64> var_1050;
    wp::float64 var_1051;
    wp::float64 var_1052;
    wp::vec_t<25, wp::float64> var_1053;
    wp::float64 var_1054;
    wp::vec_t<25, wp::float64> var_1055;
    wp::float64 var_1056;
    wp::int32 var_1057;
    wp::float64 var_1058;
    wp::float64 var_1059;
    wp::float64 var_1060;
    wp::float64 var_1061;
    wp::vec_t<25, wp::float64> var_1062;
    wp::float64 var_1063;
    wp::int32 var_1064;
    wp::float64 var_1065;
    wp::float64 var_1066;
    wp::float64 var_1067;
    wp::float64 var_1068;
    wp::float64 var_1069;
    wp::float64 var_1070;
    wp::float64 var_1071;
    wp::float64 var_1072;
    wp::float64 var_1073;
    wp::float64 var_1074;
    wp::float64 var_1075;
    wp::float64 var_1076;
    wp::float64 var_1077;
    wp::float64 var_1078;
    wp::float64 var_1079;
    wp::float64 var_1080;
    wp::vec_t<25, wp::float64> var_1081;
    wp::float64 var_1082;
    wp::int32 var_1083;
    wp::float64 var_1084;
    bool var_1085;
    wp::float64 var_1086;
    wp::float64 var_1087;
    wp::float64 var_1088;
    bool var_1089;
    const wp::int32 var_1090 = 0;
    wp::int32 var_1091;
    const wp::int32 var_1092 = 60;
    wp::range_t var_1093;
    wp::int32 var_1094;
    bool var_1095;
    bool var_1096;
    wp::float64 var_1097;
    wp::float64 var_1098;
    bool var_1099;
    wp::float64 var_1100;
    wp::float64 var_1101;
    wp::float64 var_1102;
    wp::float64 var_1103;
    wp::float64 var_1104;
    bool var_1105;
    bool var_1106;
    bool var_1107;
    wp::float64 var_1108;
    wp::float64 var_1109;
    wp::float64 var_1110;
    wp::float64 var_1111;
    wp::float64 var_1112;
    wp::vec_t<25, wp::float64> var_1113;
    wp::float64 var_1114;
    wp::float64 var_1115;
    wp::float64 var_1116;
    bool var_1117;
    wp::float64 var_1118;
    wp::float64 var_1119;
    const wp::int32 var_1120 = 1;
    bool var_1121;
    wp::float64 var_1122;
    wp::float64 var_1123;
    wp::float64 var_1124;
    const wp::int32 var_1125 = 1;
    wp::float64 var_1126;
    wp::float64 var_1127;
    const wp::int32 var_1128 = -1;
    bool var_1129;
    wp::float64 var_1130;
    wp::float64 var_1131;
    wp::float64 var_1132;
    const wp::int32 var_1133 = -1;
    wp::float64 var_1134;
    wp::float64 var_1135;
    wp::float64 var_1136;
    wp::float64 var_1137;
    wp::int32 var_1138;
    wp::float32 var_1139;
    const wp::float32 var_1140 = 1.0;
    wp::float32 var_1141;
    wp::vec_t<2, wp::float32> var_1142;
    wp::int32 var_1143;
    wp::float64 var_1144;
    const wp::float32 var_1145 = 2.0;
    wp::float32 var_1146;
    bool var_1147;
    const wp::float32 var_1148 = 1.0;
    wp::float32 var_1149;
    const wp::float32 var_1150 = 0.0;
    wp::float32 var_1151;
    wp::float32 var_1152;
    wp::vec_t<2, wp::float32> var_1153;
    //---------
    // forward
    // def first_crossing(scratch: wp.array(dtype=wp.float32), samples: wp.array2d(dtype=sample_vector), r: int, a: int,       <L 483>
    // strain_terms = term_vector()  # S_n: the spring's strain in v_n (dimensionless)        <L 502>
    var_0 = wp::vec_t<25, wp::float64>();
    // for n in range(m + 1):                                                                 <L 503>
    var_2 = wp::add(var_m, var_1);
    var_3 = wp::range(var_2);
    start_for_0:;
        if (iter_cmp(var_3) == 0) goto end_for_0;
        var_4 = wp::iter_next(var_3);
        // v = vector_section(n, base, section)                                               <L 504>
        var_5 = vector_section_0(var_4, var_base, var_section);
        // strain_terms[n] = wp.float64(scratch[v + b] - scratch[v + a]) * inv_spacing        <L 505>
        var_6 = wp::add(var_5, var_b);
        var_7 = wp::address(var_scratch, var_6);
        var_8 = wp::add(var_5, var_a);
        var_9 = wp::address(var_scratch, var_8);
        var_12 = wp::load(var_7, var_scratch, var_11);
        var_14 = wp::load(var_9, var_scratch, var_13);
        var_10 = wp::sub(var_12, var_14);
        var_15 = wp::float64(var_10);
        var_16 = wp::mul(var_15, var_inv_spacing);
        wp::assign_inplace(var_0, var_4, var_16);
        goto start_for_0;
    end_for_0:;
    // strains = sample_vector()  # the signed strain and its slope per unit theta at the sample times       <L 506>
    var_17 = wp::vec_t<8, wp::float64>();
    // slopes = sample_vector()                                                               <L 507>
    var_18 = wp::vec_t<8, wp::float64>();
    // slope0 = wp.float64(0.0)                                                               <L 508>
    var_19 = 0.0;
    // for n in range(m + 1):                                                                 <L 509>
    var_21 = wp::add(var_m, var_20);
    var_22 = wp::range(var_21);
    start_for_2:;
        if (iter_cmp(var_22) == 0) goto end_for_2;
        var_23 = wp::iter_next(var_22);
        // below = wp.float64(0.0)                                                            <L 510>
        var_24 = 0.0;
        // if n >= 1:                                                                         <L 511>
        var_26 = (var_23 >= var_25);
        if (var_26) {
            // below = strain_terms[n - 1]                                                    <L 512>
            var_28 = wp::sub(var_23, var_27);
            var_29 = wp::extract(var_0, var_28);
        }
        var_30 = wp::where(var_26, var_29, var_24);
        // above = wp.float64(0.0)                                                            <L 513>
        var_31 = 0.0;
        // if n + 1 <= m:                                                                     <L 514>
        var_33 = wp::add(var_23, var_32);
        var_34 = (var_33 <= var_m);
        if (var_34) {
            // above = strain_terms[n + 1]                                                    <L 515>
            var_36 = wp::add(var_23, var_35);
            var_37 = wp::extract(var_0, var_36);
        }
        var_38 = wp::where(var_34, var_37, var_31);
        // slope_term = z * (wp.float64(0.5) * below - strain_terms[n] + wp.float64(0.5) * above)       <L 516>
        var_39 = 0.5;
        var_40 = wp::mul(var_39, var_30);
        var_41 = wp::extract(var_0, var_23);
        var_42 = wp::sub(var_40, var_41);
        var_43 = 0.5;
        var_44 = wp::mul(var_43, var_38);
        var_45 = wp::add(var_42, var_44);
        var_46 = wp::mul(var_z, var_45);
        // if n == 0:                                                                         <L 517>
        var_48 = (var_23 == var_47);
        if (var_48) {
            // slope_term = z * (above - strain_terms[0])                                     <L 518>
            var_50 = wp::extract(var_0, var_49);
            var_51 = wp::sub(var_38, var_50);
            var_52 = wp::mul(var_z, var_51);
            // slope0 = slope_term                                                            <L 519>
            var_53 = wp::copy(var_52);
        }
        var_54 = wp::where(var_48, var_53, var_19);
        var_55 = wp::where(var_48, var_52, var_46);
        // strains += samples[r, n] * strain_terms[n]                                         <L 520>
        var_56 = wp::address(var_samples, var_r, var_23);
        var_57 = wp::extract(var_0, var_23);
        var_60 = wp::load(var_56, var_samples, var_59);
        var_58 = wp::mul(var_60, var_57);
        var_61 = wp::add(var_17, var_58);
        // slopes += samples[r, n] * slope_term                                               <L 521>
        var_62 = wp::address(var_samples, var_r, var_23);
        var_65 = wp::load(var_62, var_samples, var_64);
        var_63 = wp::mul(var_65, var_55);
        var_66 = wp::add(var_18, var_63);
        wp::assign(var_17, var_61);
        wp::assign(var_18, var_66);
        wp::assign(var_19, var_54);
        goto start_for_2;
    end_for_2:;
    // fine = wp.float64(0.125) / wp.max(z, wp.float64(1.0))  # theta of an eighth of the fastest time scale       <L 522>
    var_67 = 0.125;
    var_68 = 1.0;
    var_69 = wp::max(var_z, var_68);
    var_70 = wp::div(var_67, var_69);
    // piece = fine * wp.float64(1.000001)  # a fine piece, whatever (ta + fine) - ta rounds to       <L 523>
    var_71 = 1.000001;
    var_72 = wp::mul(var_70, var_71);
    // ya = s0  # the signed strain and its slope at the stretch's start ta                   <L 524>
    var_73 = wp::copy(var_s0);
    // da = slope0                                                                            <L 525>
    var_74 = wp::copy(var_19);
    // lo = wp.float64(-1.0)  # a bracket of the first crossing: lo below, hi at or past it       <L 526>
    var_75 = -1.0;
    // hi = wp.float64(-1.0)                                                                  <L 527>
    var_76 = -1.0;
    // g_lo = wp.float64(0.0)                                                                 <L 528>
    var_77 = 0.0;
    // g_hi = wp.float64(0.0)                                                                 <L 529>
    var_78 = 0.0;
    // for j in range(SAMPLES):                                                               <L 530>
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_80 = 0.0;
    var_81 = (var_75 < var_80);
    if (var_81) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_82 = wp::float(var_79);
        var_84 = wp::float(var_83);
        var_85 = wp::div(var_82, var_84);
        var_86 = wp::float64(var_85);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_88 = wp::add(var_79, var_87);
        var_89 = wp::float(var_88);
        var_90 = wp::float(var_83);
        var_91 = wp::div(var_89, var_90);
        var_92 = wp::float64(var_91);
        // yb = strains[j]                                                                    <L 534>
        var_93 = wp::extract(var_17, var_79);
        // db = slopes[j]                                                                     <L 535>
        var_94 = wp::extract(var_18, var_79);
        // sa = ya                                                                            <L 536>
        var_95 = wp::copy(var_73);
        // sb = yb                                                                            <L 537>
        var_96 = wp::copy(var_93);
        // if two_sided:                                                                      <L 538>
        var_97 = wp::copy(var_two_sided);
        if (var_97) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_98 = wp::abs(var_73);
            // sb = wp.abs(yb)                                                                <L 540>
            var_99 = wp::abs(var_93);
        }
        var_100 = wp::where(var_97, var_98, var_95);
        var_101 = wp::where(var_97, var_99, var_96);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_102 = wp::sub(var_92, var_86);
        var_103 = interpolated_peak_0(var_73, var_74, var_93, var_94, var_102, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_104 = wp::max(var_100, var_101);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_106 = (var_101 >= var_critical);
        var_105 = var_106;
        if (var_105) {
            var_107 = (var_103 <= var_101);
            var_105 = var_105 && var_107;
        }
        if (var_105) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_108 = wp::copy(var_86);
            // hi = tb                                                                        <L 545>
            var_109 = wp::copy(var_92);
            // g_lo = sa - critical                                                           <L 546>
            var_110 = wp::sub(var_100, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_111 = wp::sub(var_101, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_113 = (var_101 >= var_critical);
            var_112 = var_113;
            if (!var_112) {
                var_114 = 2.0;
                var_115 = wp::sub(var_103, var_104);
                var_116 = wp::mul(var_114, var_115);
                var_117 = wp::add(var_104, var_116);
                var_118 = (var_117 >= var_critical);
                var_112 = var_112 || var_118;
            }
            if (var_112) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_119 = sample_coefficients_0(var_samples, var_r, var_79, var_m);
                // w = fine                                                                   <L 551>
                var_120 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_121 = 0;
                start_for_4:;
                    if (var_121 >= 1024) goto end_for_4;
                    var_122 = var_121;
                    var_121 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_124 = 0.0;
                    var_125 = (var_75 < var_124);
                    var_123 = var_125;
                    if (var_123) {
                        var_126 = (var_86 < var_92);
                        var_123 = var_123 && var_126;
                    }
                    if (var_123) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_127 = wp::add(var_86, var_120);
                        var_128 = wp::min(var_127, var_92);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_129 = wp::mul(var_128, var_z);
                        var_130 = series_at_0(var_129, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_131 = series_strain_0(var_130, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_133 = (var_131 >= var_critical);
                        var_132 = var_133;
                        if (var_132) {
                            var_134 = wp::sub(var_128, var_86);
                            var_135 = (var_134 <= var_72);
                            var_132 = var_132 && var_135;
                        }
                        if (var_132) {
                            // lo = ta                                                        <L 558>
                            var_136 = wp::copy(var_86);
                            // hi = tq                                                        <L 559>
                            var_137 = wp::copy(var_128);
                            // g_lo = sa - critical                                           <L 560>
                            var_138 = wp::sub(var_100, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_139 = wp::sub(var_131, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_141 = (var_131 < var_critical);
                            var_140 = var_141;
                            if (var_140) {
                                var_143 = wp::sub(var_128, var_86);
                                var_144 = (var_143 <= var_72);
                                var_142 = var_144;
                                if (!var_142) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_145 = wp::mul(var_86, var_z);
                                    var_146 = wp::mul(var_128, var_z);
                                    var_147 = variation_bound_0(var_119, var_130, var_145, var_146, var_0, var_m, var_tolerance);
                                    var_148 = wp::add(var_100, var_147);
                                    var_149 = (var_148 < var_critical);
                                    var_142 = var_142 || var_149;
                                }
                                var_140 = var_140 && var_142;
                            }
                            if (var_140) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_150 = wp::copy(var_128);
                                // ca = cq                                                    <L 565>
                                var_151 = wp::copy(var_130);
                                // sa = sq                                                    <L 566>
                                var_152 = wp::copy(var_131);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_153 = 2.0;
                                var_154 = wp::mul(var_153, var_120);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_155 = wp::copy(var_70);
                            }
                            var_156 = wp::where(var_140, var_150, var_86);
                            var_157 = wp::where(var_140, var_152, var_100);
                            var_158 = wp::where(var_140, var_151, var_119);
                            var_159 = wp::where(var_140, var_154, var_155);
                        }
                        var_160 = wp::where(var_132, var_136, var_75);
                        var_161 = wp::where(var_132, var_137, var_76);
                        var_162 = wp::where(var_132, var_138, var_77);
                        var_163 = wp::where(var_132, var_139, var_78);
                        var_164 = wp::where(var_132, var_86, var_156);
                        var_165 = wp::where(var_132, var_100, var_157);
                        var_166 = wp::where(var_132, var_119, var_158);
                        var_167 = wp::where(var_132, var_120, var_159);
                    }
                    var_168 = wp::where(var_123, var_160, var_75);
                    var_169 = wp::where(var_123, var_161, var_76);
                    var_170 = wp::where(var_123, var_162, var_77);
                    var_171 = wp::where(var_123, var_163, var_78);
                    var_172 = wp::where(var_123, var_164, var_86);
                    var_173 = wp::where(var_123, var_165, var_100);
                    var_174 = wp::where(var_123, var_166, var_119);
                    var_175 = wp::where(var_123, var_167, var_120);
                    wp::assign(var_75, var_168);
                    wp::assign(var_76, var_169);
                    wp::assign(var_77, var_170);
                    wp::assign(var_78, var_171);
                    wp::assign(var_86, var_172);
                    wp::assign(var_100, var_173);
                    wp::assign(var_119, var_174);
                    wp::assign(var_120, var_175);
                    goto start_for_4;
                end_for_4:;
            }
        }
        var_176 = wp::where(var_105, var_108, var_75);
        var_177 = wp::where(var_105, var_109, var_76);
        var_178 = wp::where(var_105, var_110, var_77);
        var_179 = wp::where(var_105, var_111, var_78);
        // ya = yb                                                                            <L 570>
        var_180 = wp::copy(var_93);
        // da = db                                                                            <L 571>
        var_181 = wp::copy(var_94);
    }
    var_182 = wp::where(var_81, var_180, var_73);
    var_183 = wp::where(var_81, var_181, var_74);
    var_184 = wp::where(var_81, var_176, var_75);
    var_185 = wp::where(var_81, var_177, var_76);
    var_186 = wp::where(var_81, var_178, var_77);
    var_187 = wp::where(var_81, var_179, var_78);
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_189 = 0.0;
    var_190 = (var_184 < var_189);
    if (var_190) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_191 = wp::float(var_188);
        var_192 = wp::float(var_83);
        var_193 = wp::div(var_191, var_192);
        var_194 = wp::float64(var_193);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_196 = wp::add(var_188, var_195);
        var_197 = wp::float(var_196);
        var_198 = wp::float(var_83);
        var_199 = wp::div(var_197, var_198);
        var_200 = wp::float64(var_199);
        // yb = strains[j]                                                                    <L 534>
        var_201 = wp::extract(var_17, var_188);
        // db = slopes[j]                                                                     <L 535>
        var_202 = wp::extract(var_18, var_188);
        // sa = ya                                                                            <L 536>
        var_203 = wp::copy(var_182);
        // sb = yb                                                                            <L 537>
        var_204 = wp::copy(var_201);
        // if two_sided:                                                                      <L 538>
        var_205 = wp::copy(var_two_sided);
        if (var_205) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_206 = wp::abs(var_182);
            // sb = wp.abs(yb)                                                                <L 540>
            var_207 = wp::abs(var_201);
        }
        var_208 = wp::where(var_205, var_206, var_203);
        var_209 = wp::where(var_205, var_207, var_204);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_210 = wp::sub(var_200, var_194);
        var_211 = interpolated_peak_0(var_182, var_183, var_201, var_202, var_210, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_212 = wp::max(var_208, var_209);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_214 = (var_209 >= var_critical);
        var_213 = var_214;
        if (var_213) {
            var_215 = (var_211 <= var_209);
            var_213 = var_213 && var_215;
        }
        if (var_213) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_216 = wp::copy(var_194);
            // hi = tb                                                                        <L 545>
            var_217 = wp::copy(var_200);
            // g_lo = sa - critical                                                           <L 546>
            var_218 = wp::sub(var_208, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_219 = wp::sub(var_209, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_221 = (var_209 >= var_critical);
            var_220 = var_221;
            if (!var_220) {
                var_222 = 2.0;
                var_223 = wp::sub(var_211, var_212);
                var_224 = wp::mul(var_222, var_223);
                var_225 = wp::add(var_212, var_224);
                var_226 = (var_225 >= var_critical);
                var_220 = var_220 || var_226;
            }
            if (var_220) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_227 = sample_coefficients_0(var_samples, var_r, var_188, var_m);
                // w = fine                                                                   <L 551>
                var_228 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_229 = 0;
                start_for_6:;
                    if (var_229 >= 1024) goto end_for_6;
                    var_230 = var_229;
                    var_229 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_232 = 0.0;
                    var_233 = (var_184 < var_232);
                    var_231 = var_233;
                    if (var_231) {
                        var_234 = (var_194 < var_200);
                        var_231 = var_231 && var_234;
                    }
                    if (var_231) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_235 = wp::add(var_194, var_228);
                        var_236 = wp::min(var_235, var_200);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_237 = wp::mul(var_236, var_z);
                        var_238 = series_at_0(var_237, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_239 = series_strain_0(var_238, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_241 = (var_239 >= var_critical);
                        var_240 = var_241;
                        if (var_240) {
                            var_242 = wp::sub(var_236, var_194);
                            var_243 = (var_242 <= var_72);
                            var_240 = var_240 && var_243;
                        }
                        if (var_240) {
                            // lo = ta                                                        <L 558>
                            var_244 = wp::copy(var_194);
                            // hi = tq                                                        <L 559>
                            var_245 = wp::copy(var_236);
                            // g_lo = sa - critical                                           <L 560>
                            var_246 = wp::sub(var_208, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_247 = wp::sub(var_239, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_249 = (var_239 < var_critical);
                            var_248 = var_249;
                            if (var_248) {
                                var_251 = wp::sub(var_236, var_194);
                                var_252 = (var_251 <= var_72);
                                var_250 = var_252;
                                if (!var_250) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_253 = wp::mul(var_194, var_z);
                                    var_254 = wp::mul(var_236, var_z);
                                    var_255 = variation_bound_0(var_227, var_238, var_253, var_254, var_0, var_m, var_tolerance);
                                    var_256 = wp::add(var_208, var_255);
                                    var_257 = (var_256 < var_critical);
                                    var_250 = var_250 || var_257;
                                }
                                var_248 = var_248 && var_250;
                            }
                            if (var_248) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_258 = wp::copy(var_236);
                                // ca = cq                                                    <L 565>
                                var_259 = wp::copy(var_238);
                                // sa = sq                                                    <L 566>
                                var_260 = wp::copy(var_239);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_261 = 2.0;
                                var_262 = wp::mul(var_261, var_228);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_263 = wp::copy(var_70);
                            }
                            var_264 = wp::where(var_248, var_258, var_194);
                            var_265 = wp::where(var_248, var_260, var_208);
                            var_266 = wp::where(var_248, var_259, var_227);
                            var_267 = wp::where(var_248, var_262, var_263);
                        }
                        var_268 = wp::where(var_240, var_244, var_184);
                        var_269 = wp::where(var_240, var_245, var_185);
                        var_270 = wp::where(var_240, var_246, var_186);
                        var_271 = wp::where(var_240, var_247, var_187);
                        var_272 = wp::where(var_240, var_194, var_264);
                        var_273 = wp::where(var_240, var_208, var_265);
                        var_274 = wp::where(var_240, var_227, var_266);
                        var_275 = wp::where(var_240, var_228, var_267);
                    }
                    var_276 = wp::where(var_231, var_268, var_184);
                    var_277 = wp::where(var_231, var_269, var_185);
                    var_278 = wp::where(var_231, var_270, var_186);
                    var_279 = wp::where(var_231, var_271, var_187);
                    var_280 = wp::where(var_231, var_272, var_194);
                    var_281 = wp::where(var_231, var_273, var_208);
                    var_282 = wp::where(var_231, var_274, var_227);
                    var_283 = wp::where(var_231, var_275, var_228);
                    var_284 = wp::where(var_231, var_236, var_128);
                    var_285 = wp::where(var_231, var_238, var_130);
                    var_286 = wp::where(var_231, var_239, var_131);
                    wp::assign(var_184, var_276);
                    wp::assign(var_185, var_277);
                    wp::assign(var_186, var_278);
                    wp::assign(var_187, var_279);
                    wp::assign(var_194, var_280);
                    wp::assign(var_208, var_281);
                    wp::assign(var_227, var_282);
                    wp::assign(var_228, var_283);
                    wp::assign(var_128, var_284);
                    wp::assign(var_130, var_285);
                    wp::assign(var_131, var_286);
                    goto start_for_6;
                end_for_6:;
            }
            var_287 = wp::where(var_220, var_227, var_119);
            var_288 = wp::where(var_220, var_228, var_120);
            var_289 = wp::where(var_220, var_230, var_122);
        }
        var_290 = wp::where(var_213, var_216, var_184);
        var_291 = wp::where(var_213, var_217, var_185);
        var_292 = wp::where(var_213, var_218, var_186);
        var_293 = wp::where(var_213, var_219, var_187);
        var_294 = wp::where(var_213, var_119, var_287);
        var_295 = wp::where(var_213, var_120, var_288);
        var_296 = wp::where(var_213, var_122, var_289);
        // ya = yb                                                                            <L 570>
        var_297 = wp::copy(var_201);
        // da = db                                                                            <L 571>
        var_298 = wp::copy(var_202);
    }
    var_299 = wp::where(var_190, var_297, var_182);
    var_300 = wp::where(var_190, var_298, var_183);
    var_301 = wp::where(var_190, var_290, var_184);
    var_302 = wp::where(var_190, var_291, var_185);
    var_303 = wp::where(var_190, var_292, var_186);
    var_304 = wp::where(var_190, var_293, var_187);
    var_305 = wp::where(var_190, var_194, var_86);
    var_306 = wp::where(var_190, var_200, var_92);
    var_307 = wp::where(var_190, var_201, var_93);
    var_308 = wp::where(var_190, var_202, var_94);
    var_309 = wp::where(var_190, var_208, var_100);
    var_310 = wp::where(var_190, var_209, var_101);
    var_311 = wp::where(var_190, var_211, var_103);
    var_312 = wp::where(var_190, var_212, var_104);
    var_313 = wp::where(var_190, var_294, var_119);
    var_314 = wp::where(var_190, var_295, var_120);
    var_315 = wp::where(var_190, var_296, var_122);
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_317 = 0.0;
    var_318 = (var_301 < var_317);
    if (var_318) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_319 = wp::float(var_316);
        var_320 = wp::float(var_83);
        var_321 = wp::div(var_319, var_320);
        var_322 = wp::float64(var_321);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_324 = wp::add(var_316, var_323);
        var_325 = wp::float(var_324);
        var_326 = wp::float(var_83);
        var_327 = wp::div(var_325, var_326);
        var_328 = wp::float64(var_327);
        // yb = strains[j]                                                                    <L 534>
        var_329 = wp::extract(var_17, var_316);
        // db = slopes[j]                                                                     <L 535>
        var_330 = wp::extract(var_18, var_316);
        // sa = ya                                                                            <L 536>
        var_331 = wp::copy(var_299);
        // sb = yb                                                                            <L 537>
        var_332 = wp::copy(var_329);
        // if two_sided:                                                                      <L 538>
        var_333 = wp::copy(var_two_sided);
        if (var_333) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_334 = wp::abs(var_299);
            // sb = wp.abs(yb)                                                                <L 540>
            var_335 = wp::abs(var_329);
        }
        var_336 = wp::where(var_333, var_334, var_331);
        var_337 = wp::where(var_333, var_335, var_332);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_338 = wp::sub(var_328, var_322);
        var_339 = interpolated_peak_0(var_299, var_300, var_329, var_330, var_338, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_340 = wp::max(var_336, var_337);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_342 = (var_337 >= var_critical);
        var_341 = var_342;
        if (var_341) {
            var_343 = (var_339 <= var_337);
            var_341 = var_341 && var_343;
        }
        if (var_341) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_344 = wp::copy(var_322);
            // hi = tb                                                                        <L 545>
            var_345 = wp::copy(var_328);
            // g_lo = sa - critical                                                           <L 546>
            var_346 = wp::sub(var_336, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_347 = wp::sub(var_337, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_349 = (var_337 >= var_critical);
            var_348 = var_349;
            if (!var_348) {
                var_350 = 2.0;
                var_351 = wp::sub(var_339, var_340);
                var_352 = wp::mul(var_350, var_351);
                var_353 = wp::add(var_340, var_352);
                var_354 = (var_353 >= var_critical);
                var_348 = var_348 || var_354;
            }
            if (var_348) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_355 = sample_coefficients_0(var_samples, var_r, var_316, var_m);
                // w = fine                                                                   <L 551>
                var_356 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_357 = 0;
                start_for_8:;
                    if (var_357 >= 1024) goto end_for_8;
                    var_358 = var_357;
                    var_357 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_360 = 0.0;
                    var_361 = (var_301 < var_360);
                    var_359 = var_361;
                    if (var_359) {
                        var_362 = (var_322 < var_328);
                        var_359 = var_359 && var_362;
                    }
                    if (var_359) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_363 = wp::add(var_322, var_356);
                        var_364 = wp::min(var_363, var_328);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_365 = wp::mul(var_364, var_z);
                        var_366 = series_at_0(var_365, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_367 = series_strain_0(var_366, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_369 = (var_367 >= var_critical);
                        var_368 = var_369;
                        if (var_368) {
                            var_370 = wp::sub(var_364, var_322);
                            var_371 = (var_370 <= var_72);
                            var_368 = var_368 && var_371;
                        }
                        if (var_368) {
                            // lo = ta                                                        <L 558>
                            var_372 = wp::copy(var_322);
                            // hi = tq                                                        <L 559>
                            var_373 = wp::copy(var_364);
                            // g_lo = sa - critical                                           <L 560>
                            var_374 = wp::sub(var_336, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_375 = wp::sub(var_367, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_377 = (var_367 < var_critical);
                            var_376 = var_377;
                            if (var_376) {
                                var_379 = wp::sub(var_364, var_322);
                                var_380 = (var_379 <= var_72);
                                var_378 = var_380;
                                if (!var_378) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_381 = wp::mul(var_322, var_z);
                                    var_382 = wp::mul(var_364, var_z);
                                    var_383 = variation_bound_0(var_355, var_366, var_381, var_382, var_0, var_m, var_tolerance);
                                    var_384 = wp::add(var_336, var_383);
                                    var_385 = (var_384 < var_critical);
                                    var_378 = var_378 || var_385;
                                }
                                var_376 = var_376 && var_378;
                            }
                            if (var_376) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_386 = wp::copy(var_364);
                                // ca = cq                                                    <L 565>
                                var_387 = wp::copy(var_366);
                                // sa = sq                                                    <L 566>
                                var_388 = wp::copy(var_367);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_389 = 2.0;
                                var_390 = wp::mul(var_389, var_356);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_391 = wp::copy(var_70);
                            }
                            var_392 = wp::where(var_376, var_386, var_322);
                            var_393 = wp::where(var_376, var_388, var_336);
                            var_394 = wp::where(var_376, var_387, var_355);
                            var_395 = wp::where(var_376, var_390, var_391);
                        }
                        var_396 = wp::where(var_368, var_372, var_301);
                        var_397 = wp::where(var_368, var_373, var_302);
                        var_398 = wp::where(var_368, var_374, var_303);
                        var_399 = wp::where(var_368, var_375, var_304);
                        var_400 = wp::where(var_368, var_322, var_392);
                        var_401 = wp::where(var_368, var_336, var_393);
                        var_402 = wp::where(var_368, var_355, var_394);
                        var_403 = wp::where(var_368, var_356, var_395);
                    }
                    var_404 = wp::where(var_359, var_396, var_301);
                    var_405 = wp::where(var_359, var_397, var_302);
                    var_406 = wp::where(var_359, var_398, var_303);
                    var_407 = wp::where(var_359, var_399, var_304);
                    var_408 = wp::where(var_359, var_400, var_322);
                    var_409 = wp::where(var_359, var_401, var_336);
                    var_410 = wp::where(var_359, var_402, var_355);
                    var_411 = wp::where(var_359, var_403, var_356);
                    var_412 = wp::where(var_359, var_364, var_128);
                    var_413 = wp::where(var_359, var_366, var_130);
                    var_414 = wp::where(var_359, var_367, var_131);
                    wp::assign(var_301, var_404);
                    wp::assign(var_302, var_405);
                    wp::assign(var_303, var_406);
                    wp::assign(var_304, var_407);
                    wp::assign(var_322, var_408);
                    wp::assign(var_336, var_409);
                    wp::assign(var_355, var_410);
                    wp::assign(var_356, var_411);
                    wp::assign(var_128, var_412);
                    wp::assign(var_130, var_413);
                    wp::assign(var_131, var_414);
                    goto start_for_8;
                end_for_8:;
            }
            var_415 = wp::where(var_348, var_355, var_313);
            var_416 = wp::where(var_348, var_356, var_314);
            var_417 = wp::where(var_348, var_358, var_315);
        }
        var_418 = wp::where(var_341, var_344, var_301);
        var_419 = wp::where(var_341, var_345, var_302);
        var_420 = wp::where(var_341, var_346, var_303);
        var_421 = wp::where(var_341, var_347, var_304);
        var_422 = wp::where(var_341, var_313, var_415);
        var_423 = wp::where(var_341, var_314, var_416);
        var_424 = wp::where(var_341, var_315, var_417);
        // ya = yb                                                                            <L 570>
        var_425 = wp::copy(var_329);
        // da = db                                                                            <L 571>
        var_426 = wp::copy(var_330);
    }
    var_427 = wp::where(var_318, var_425, var_299);
    var_428 = wp::where(var_318, var_426, var_300);
    var_429 = wp::where(var_318, var_418, var_301);
    var_430 = wp::where(var_318, var_419, var_302);
    var_431 = wp::where(var_318, var_420, var_303);
    var_432 = wp::where(var_318, var_421, var_304);
    var_433 = wp::where(var_318, var_322, var_305);
    var_434 = wp::where(var_318, var_328, var_306);
    var_435 = wp::where(var_318, var_329, var_307);
    var_436 = wp::where(var_318, var_330, var_308);
    var_437 = wp::where(var_318, var_336, var_309);
    var_438 = wp::where(var_318, var_337, var_310);
    var_439 = wp::where(var_318, var_339, var_311);
    var_440 = wp::where(var_318, var_340, var_312);
    var_441 = wp::where(var_318, var_422, var_313);
    var_442 = wp::where(var_318, var_423, var_314);
    var_443 = wp::where(var_318, var_424, var_315);
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_445 = 0.0;
    var_446 = (var_429 < var_445);
    if (var_446) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_447 = wp::float(var_444);
        var_448 = wp::float(var_83);
        var_449 = wp::div(var_447, var_448);
        var_450 = wp::float64(var_449);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_452 = wp::add(var_444, var_451);
        var_453 = wp::float(var_452);
        var_454 = wp::float(var_83);
        var_455 = wp::div(var_453, var_454);
        var_456 = wp::float64(var_455);
        // yb = strains[j]                                                                    <L 534>
        var_457 = wp::extract(var_17, var_444);
        // db = slopes[j]                                                                     <L 535>
        var_458 = wp::extract(var_18, var_444);
        // sa = ya                                                                            <L 536>
        var_459 = wp::copy(var_427);
        // sb = yb                                                                            <L 537>
        var_460 = wp::copy(var_457);
        // if two_sided:                                                                      <L 538>
        var_461 = wp::copy(var_two_sided);
        if (var_461) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_462 = wp::abs(var_427);
            // sb = wp.abs(yb)                                                                <L 540>
            var_463 = wp::abs(var_457);
        }
        var_464 = wp::where(var_461, var_462, var_459);
        var_465 = wp::where(var_461, var_463, var_460);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_466 = wp::sub(var_456, var_450);
        var_467 = interpolated_peak_0(var_427, var_428, var_457, var_458, var_466, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_468 = wp::max(var_464, var_465);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_470 = (var_465 >= var_critical);
        var_469 = var_470;
        if (var_469) {
            var_471 = (var_467 <= var_465);
            var_469 = var_469 && var_471;
        }
        if (var_469) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_472 = wp::copy(var_450);
            // hi = tb                                                                        <L 545>
            var_473 = wp::copy(var_456);
            // g_lo = sa - critical                                                           <L 546>
            var_474 = wp::sub(var_464, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_475 = wp::sub(var_465, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_477 = (var_465 >= var_critical);
            var_476 = var_477;
            if (!var_476) {
                var_478 = 2.0;
                var_479 = wp::sub(var_467, var_468);
                var_480 = wp::mul(var_478, var_479);
                var_481 = wp::add(var_468, var_480);
                var_482 = (var_481 >= var_critical);
                var_476 = var_476 || var_482;
            }
            if (var_476) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_483 = sample_coefficients_0(var_samples, var_r, var_444, var_m);
                // w = fine                                                                   <L 551>
                var_484 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_485 = 0;
                start_for_10:;
                    if (var_485 >= 1024) goto end_for_10;
                    var_486 = var_485;
                    var_485 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_488 = 0.0;
                    var_489 = (var_429 < var_488);
                    var_487 = var_489;
                    if (var_487) {
                        var_490 = (var_450 < var_456);
                        var_487 = var_487 && var_490;
                    }
                    if (var_487) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_491 = wp::add(var_450, var_484);
                        var_492 = wp::min(var_491, var_456);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_493 = wp::mul(var_492, var_z);
                        var_494 = series_at_0(var_493, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_495 = series_strain_0(var_494, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_497 = (var_495 >= var_critical);
                        var_496 = var_497;
                        if (var_496) {
                            var_498 = wp::sub(var_492, var_450);
                            var_499 = (var_498 <= var_72);
                            var_496 = var_496 && var_499;
                        }
                        if (var_496) {
                            // lo = ta                                                        <L 558>
                            var_500 = wp::copy(var_450);
                            // hi = tq                                                        <L 559>
                            var_501 = wp::copy(var_492);
                            // g_lo = sa - critical                                           <L 560>
                            var_502 = wp::sub(var_464, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_503 = wp::sub(var_495, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_505 = (var_495 < var_critical);
                            var_504 = var_505;
                            if (var_504) {
                                var_507 = wp::sub(var_492, var_450);
                                var_508 = (var_507 <= var_72);
                                var_506 = var_508;
                                if (!var_506) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_509 = wp::mul(var_450, var_z);
                                    var_510 = wp::mul(var_492, var_z);
                                    var_511 = variation_bound_0(var_483, var_494, var_509, var_510, var_0, var_m, var_tolerance);
                                    var_512 = wp::add(var_464, var_511);
                                    var_513 = (var_512 < var_critical);
                                    var_506 = var_506 || var_513;
                                }
                                var_504 = var_504 && var_506;
                            }
                            if (var_504) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_514 = wp::copy(var_492);
                                // ca = cq                                                    <L 565>
                                var_515 = wp::copy(var_494);
                                // sa = sq                                                    <L 566>
                                var_516 = wp::copy(var_495);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_517 = 2.0;
                                var_518 = wp::mul(var_517, var_484);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_519 = wp::copy(var_70);
                            }
                            var_520 = wp::where(var_504, var_514, var_450);
                            var_521 = wp::where(var_504, var_516, var_464);
                            var_522 = wp::where(var_504, var_515, var_483);
                            var_523 = wp::where(var_504, var_518, var_519);
                        }
                        var_524 = wp::where(var_496, var_500, var_429);
                        var_525 = wp::where(var_496, var_501, var_430);
                        var_526 = wp::where(var_496, var_502, var_431);
                        var_527 = wp::where(var_496, var_503, var_432);
                        var_528 = wp::where(var_496, var_450, var_520);
                        var_529 = wp::where(var_496, var_464, var_521);
                        var_530 = wp::where(var_496, var_483, var_522);
                        var_531 = wp::where(var_496, var_484, var_523);
                    }
                    var_532 = wp::where(var_487, var_524, var_429);
                    var_533 = wp::where(var_487, var_525, var_430);
                    var_534 = wp::where(var_487, var_526, var_431);
                    var_535 = wp::where(var_487, var_527, var_432);
                    var_536 = wp::where(var_487, var_528, var_450);
                    var_537 = wp::where(var_487, var_529, var_464);
                    var_538 = wp::where(var_487, var_530, var_483);
                    var_539 = wp::where(var_487, var_531, var_484);
                    var_540 = wp::where(var_487, var_492, var_128);
                    var_541 = wp::where(var_487, var_494, var_130);
                    var_542 = wp::where(var_487, var_495, var_131);
                    wp::assign(var_429, var_532);
                    wp::assign(var_430, var_533);
                    wp::assign(var_431, var_534);
                    wp::assign(var_432, var_535);
                    wp::assign(var_450, var_536);
                    wp::assign(var_464, var_537);
                    wp::assign(var_483, var_538);
                    wp::assign(var_484, var_539);
                    wp::assign(var_128, var_540);
                    wp::assign(var_130, var_541);
                    wp::assign(var_131, var_542);
                    goto start_for_10;
                end_for_10:;
            }
            var_543 = wp::where(var_476, var_483, var_441);
            var_544 = wp::where(var_476, var_484, var_442);
            var_545 = wp::where(var_476, var_486, var_443);
        }
        var_546 = wp::where(var_469, var_472, var_429);
        var_547 = wp::where(var_469, var_473, var_430);
        var_548 = wp::where(var_469, var_474, var_431);
        var_549 = wp::where(var_469, var_475, var_432);
        var_550 = wp::where(var_469, var_441, var_543);
        var_551 = wp::where(var_469, var_442, var_544);
        var_552 = wp::where(var_469, var_443, var_545);
        // ya = yb                                                                            <L 570>
        var_553 = wp::copy(var_457);
        // da = db                                                                            <L 571>
        var_554 = wp::copy(var_458);
    }
    var_555 = wp::where(var_446, var_553, var_427);
    var_556 = wp::where(var_446, var_554, var_428);
    var_557 = wp::where(var_446, var_546, var_429);
    var_558 = wp::where(var_446, var_547, var_430);
    var_559 = wp::where(var_446, var_548, var_431);
    var_560 = wp::where(var_446, var_549, var_432);
    var_561 = wp::where(var_446, var_450, var_433);
    var_562 = wp::where(var_446, var_456, var_434);
    var_563 = wp::where(var_446, var_457, var_435);
    var_564 = wp::where(var_446, var_458, var_436);
    var_565 = wp::where(var_446, var_464, var_437);
    var_566 = wp::where(var_446, var_465, var_438);
    var_567 = wp::where(var_446, var_467, var_439);
    var_568 = wp::where(var_446, var_468, var_440);
    var_569 = wp::where(var_446, var_550, var_441);
    var_570 = wp::where(var_446, var_551, var_442);
    var_571 = wp::where(var_446, var_552, var_443);
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_573 = 0.0;
    var_574 = (var_557 < var_573);
    if (var_574) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_575 = wp::float(var_572);
        var_576 = wp::float(var_83);
        var_577 = wp::div(var_575, var_576);
        var_578 = wp::float64(var_577);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_580 = wp::add(var_572, var_579);
        var_581 = wp::float(var_580);
        var_582 = wp::float(var_83);
        var_583 = wp::div(var_581, var_582);
        var_584 = wp::float64(var_583);
        // yb = strains[j]                                                                    <L 534>
        var_585 = wp::extract(var_17, var_572);
        // db = slopes[j]                                                                     <L 535>
        var_586 = wp::extract(var_18, var_572);
        // sa = ya                                                                            <L 536>
        var_587 = wp::copy(var_555);
        // sb = yb                                                                            <L 537>
        var_588 = wp::copy(var_585);
        // if two_sided:                                                                      <L 538>
        var_589 = wp::copy(var_two_sided);
        if (var_589) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_590 = wp::abs(var_555);
            // sb = wp.abs(yb)                                                                <L 540>
            var_591 = wp::abs(var_585);
        }
        var_592 = wp::where(var_589, var_590, var_587);
        var_593 = wp::where(var_589, var_591, var_588);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_594 = wp::sub(var_584, var_578);
        var_595 = interpolated_peak_0(var_555, var_556, var_585, var_586, var_594, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_596 = wp::max(var_592, var_593);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_598 = (var_593 >= var_critical);
        var_597 = var_598;
        if (var_597) {
            var_599 = (var_595 <= var_593);
            var_597 = var_597 && var_599;
        }
        if (var_597) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_600 = wp::copy(var_578);
            // hi = tb                                                                        <L 545>
            var_601 = wp::copy(var_584);
            // g_lo = sa - critical                                                           <L 546>
            var_602 = wp::sub(var_592, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_603 = wp::sub(var_593, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_605 = (var_593 >= var_critical);
            var_604 = var_605;
            if (!var_604) {
                var_606 = 2.0;
                var_607 = wp::sub(var_595, var_596);
                var_608 = wp::mul(var_606, var_607);
                var_609 = wp::add(var_596, var_608);
                var_610 = (var_609 >= var_critical);
                var_604 = var_604 || var_610;
            }
            if (var_604) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_611 = sample_coefficients_0(var_samples, var_r, var_572, var_m);
                // w = fine                                                                   <L 551>
                var_612 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_613 = 0;
                start_for_12:;
                    if (var_613 >= 1024) goto end_for_12;
                    var_614 = var_613;
                    var_613 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_616 = 0.0;
                    var_617 = (var_557 < var_616);
                    var_615 = var_617;
                    if (var_615) {
                        var_618 = (var_578 < var_584);
                        var_615 = var_615 && var_618;
                    }
                    if (var_615) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_619 = wp::add(var_578, var_612);
                        var_620 = wp::min(var_619, var_584);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_621 = wp::mul(var_620, var_z);
                        var_622 = series_at_0(var_621, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_623 = series_strain_0(var_622, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_625 = (var_623 >= var_critical);
                        var_624 = var_625;
                        if (var_624) {
                            var_626 = wp::sub(var_620, var_578);
                            var_627 = (var_626 <= var_72);
                            var_624 = var_624 && var_627;
                        }
                        if (var_624) {
                            // lo = ta                                                        <L 558>
                            var_628 = wp::copy(var_578);
                            // hi = tq                                                        <L 559>
                            var_629 = wp::copy(var_620);
                            // g_lo = sa - critical                                           <L 560>
                            var_630 = wp::sub(var_592, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_631 = wp::sub(var_623, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_633 = (var_623 < var_critical);
                            var_632 = var_633;
                            if (var_632) {
                                var_635 = wp::sub(var_620, var_578);
                                var_636 = (var_635 <= var_72);
                                var_634 = var_636;
                                if (!var_634) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_637 = wp::mul(var_578, var_z);
                                    var_638 = wp::mul(var_620, var_z);
                                    var_639 = variation_bound_0(var_611, var_622, var_637, var_638, var_0, var_m, var_tolerance);
                                    var_640 = wp::add(var_592, var_639);
                                    var_641 = (var_640 < var_critical);
                                    var_634 = var_634 || var_641;
                                }
                                var_632 = var_632 && var_634;
                            }
                            if (var_632) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_642 = wp::copy(var_620);
                                // ca = cq                                                    <L 565>
                                var_643 = wp::copy(var_622);
                                // sa = sq                                                    <L 566>
                                var_644 = wp::copy(var_623);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_645 = 2.0;
                                var_646 = wp::mul(var_645, var_612);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_647 = wp::copy(var_70);
                            }
                            var_648 = wp::where(var_632, var_642, var_578);
                            var_649 = wp::where(var_632, var_644, var_592);
                            var_650 = wp::where(var_632, var_643, var_611);
                            var_651 = wp::where(var_632, var_646, var_647);
                        }
                        var_652 = wp::where(var_624, var_628, var_557);
                        var_653 = wp::where(var_624, var_629, var_558);
                        var_654 = wp::where(var_624, var_630, var_559);
                        var_655 = wp::where(var_624, var_631, var_560);
                        var_656 = wp::where(var_624, var_578, var_648);
                        var_657 = wp::where(var_624, var_592, var_649);
                        var_658 = wp::where(var_624, var_611, var_650);
                        var_659 = wp::where(var_624, var_612, var_651);
                    }
                    var_660 = wp::where(var_615, var_652, var_557);
                    var_661 = wp::where(var_615, var_653, var_558);
                    var_662 = wp::where(var_615, var_654, var_559);
                    var_663 = wp::where(var_615, var_655, var_560);
                    var_664 = wp::where(var_615, var_656, var_578);
                    var_665 = wp::where(var_615, var_657, var_592);
                    var_666 = wp::where(var_615, var_658, var_611);
                    var_667 = wp::where(var_615, var_659, var_612);
                    var_668 = wp::where(var_615, var_620, var_128);
                    var_669 = wp::where(var_615, var_622, var_130);
                    var_670 = wp::where(var_615, var_623, var_131);
                    wp::assign(var_557, var_660);
                    wp::assign(var_558, var_661);
                    wp::assign(var_559, var_662);
                    wp::assign(var_560, var_663);
                    wp::assign(var_578, var_664);
                    wp::assign(var_592, var_665);
                    wp::assign(var_611, var_666);
                    wp::assign(var_612, var_667);
                    wp::assign(var_128, var_668);
                    wp::assign(var_130, var_669);
                    wp::assign(var_131, var_670);
                    goto start_for_12;
                end_for_12:;
            }
            var_671 = wp::where(var_604, var_611, var_569);
            var_672 = wp::where(var_604, var_612, var_570);
            var_673 = wp::where(var_604, var_614, var_571);
        }
        var_674 = wp::where(var_597, var_600, var_557);
        var_675 = wp::where(var_597, var_601, var_558);
        var_676 = wp::where(var_597, var_602, var_559);
        var_677 = wp::where(var_597, var_603, var_560);
        var_678 = wp::where(var_597, var_569, var_671);
        var_679 = wp::where(var_597, var_570, var_672);
        var_680 = wp::where(var_597, var_571, var_673);
        // ya = yb                                                                            <L 570>
        var_681 = wp::copy(var_585);
        // da = db                                                                            <L 571>
        var_682 = wp::copy(var_586);
    }
    var_683 = wp::where(var_574, var_681, var_555);
    var_684 = wp::where(var_574, var_682, var_556);
    var_685 = wp::where(var_574, var_674, var_557);
    var_686 = wp::where(var_574, var_675, var_558);
    var_687 = wp::where(var_574, var_676, var_559);
    var_688 = wp::where(var_574, var_677, var_560);
    var_689 = wp::where(var_574, var_578, var_561);
    var_690 = wp::where(var_574, var_584, var_562);
    var_691 = wp::where(var_574, var_585, var_563);
    var_692 = wp::where(var_574, var_586, var_564);
    var_693 = wp::where(var_574, var_592, var_565);
    var_694 = wp::where(var_574, var_593, var_566);
    var_695 = wp::where(var_574, var_595, var_567);
    var_696 = wp::where(var_574, var_596, var_568);
    var_697 = wp::where(var_574, var_678, var_569);
    var_698 = wp::where(var_574, var_679, var_570);
    var_699 = wp::where(var_574, var_680, var_571);
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_701 = 0.0;
    var_702 = (var_685 < var_701);
    if (var_702) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_703 = wp::float(var_700);
        var_704 = wp::float(var_83);
        var_705 = wp::div(var_703, var_704);
        var_706 = wp::float64(var_705);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_708 = wp::add(var_700, var_707);
        var_709 = wp::float(var_708);
        var_710 = wp::float(var_83);
        var_711 = wp::div(var_709, var_710);
        var_712 = wp::float64(var_711);
        // yb = strains[j]                                                                    <L 534>
        var_713 = wp::extract(var_17, var_700);
        // db = slopes[j]                                                                     <L 535>
        var_714 = wp::extract(var_18, var_700);
        // sa = ya                                                                            <L 536>
        var_715 = wp::copy(var_683);
        // sb = yb                                                                            <L 537>
        var_716 = wp::copy(var_713);
        // if two_sided:                                                                      <L 538>
        var_717 = wp::copy(var_two_sided);
        if (var_717) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_718 = wp::abs(var_683);
            // sb = wp.abs(yb)                                                                <L 540>
            var_719 = wp::abs(var_713);
        }
        var_720 = wp::where(var_717, var_718, var_715);
        var_721 = wp::where(var_717, var_719, var_716);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_722 = wp::sub(var_712, var_706);
        var_723 = interpolated_peak_0(var_683, var_684, var_713, var_714, var_722, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_724 = wp::max(var_720, var_721);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_726 = (var_721 >= var_critical);
        var_725 = var_726;
        if (var_725) {
            var_727 = (var_723 <= var_721);
            var_725 = var_725 && var_727;
        }
        if (var_725) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_728 = wp::copy(var_706);
            // hi = tb                                                                        <L 545>
            var_729 = wp::copy(var_712);
            // g_lo = sa - critical                                                           <L 546>
            var_730 = wp::sub(var_720, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_731 = wp::sub(var_721, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_733 = (var_721 >= var_critical);
            var_732 = var_733;
            if (!var_732) {
                var_734 = 2.0;
                var_735 = wp::sub(var_723, var_724);
                var_736 = wp::mul(var_734, var_735);
                var_737 = wp::add(var_724, var_736);
                var_738 = (var_737 >= var_critical);
                var_732 = var_732 || var_738;
            }
            if (var_732) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_739 = sample_coefficients_0(var_samples, var_r, var_700, var_m);
                // w = fine                                                                   <L 551>
                var_740 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_741 = 0;
                start_for_14:;
                    if (var_741 >= 1024) goto end_for_14;
                    var_742 = var_741;
                    var_741 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_744 = 0.0;
                    var_745 = (var_685 < var_744);
                    var_743 = var_745;
                    if (var_743) {
                        var_746 = (var_706 < var_712);
                        var_743 = var_743 && var_746;
                    }
                    if (var_743) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_747 = wp::add(var_706, var_740);
                        var_748 = wp::min(var_747, var_712);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_749 = wp::mul(var_748, var_z);
                        var_750 = series_at_0(var_749, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_751 = series_strain_0(var_750, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_753 = (var_751 >= var_critical);
                        var_752 = var_753;
                        if (var_752) {
                            var_754 = wp::sub(var_748, var_706);
                            var_755 = (var_754 <= var_72);
                            var_752 = var_752 && var_755;
                        }
                        if (var_752) {
                            // lo = ta                                                        <L 558>
                            var_756 = wp::copy(var_706);
                            // hi = tq                                                        <L 559>
                            var_757 = wp::copy(var_748);
                            // g_lo = sa - critical                                           <L 560>
                            var_758 = wp::sub(var_720, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_759 = wp::sub(var_751, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_761 = (var_751 < var_critical);
                            var_760 = var_761;
                            if (var_760) {
                                var_763 = wp::sub(var_748, var_706);
                                var_764 = (var_763 <= var_72);
                                var_762 = var_764;
                                if (!var_762) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_765 = wp::mul(var_706, var_z);
                                    var_766 = wp::mul(var_748, var_z);
                                    var_767 = variation_bound_0(var_739, var_750, var_765, var_766, var_0, var_m, var_tolerance);
                                    var_768 = wp::add(var_720, var_767);
                                    var_769 = (var_768 < var_critical);
                                    var_762 = var_762 || var_769;
                                }
                                var_760 = var_760 && var_762;
                            }
                            if (var_760) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_770 = wp::copy(var_748);
                                // ca = cq                                                    <L 565>
                                var_771 = wp::copy(var_750);
                                // sa = sq                                                    <L 566>
                                var_772 = wp::copy(var_751);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_773 = 2.0;
                                var_774 = wp::mul(var_773, var_740);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_775 = wp::copy(var_70);
                            }
                            var_776 = wp::where(var_760, var_770, var_706);
                            var_777 = wp::where(var_760, var_772, var_720);
                            var_778 = wp::where(var_760, var_771, var_739);
                            var_779 = wp::where(var_760, var_774, var_775);
                        }
                        var_780 = wp::where(var_752, var_756, var_685);
                        var_781 = wp::where(var_752, var_757, var_686);
                        var_782 = wp::where(var_752, var_758, var_687);
                        var_783 = wp::where(var_752, var_759, var_688);
                        var_784 = wp::where(var_752, var_706, var_776);
                        var_785 = wp::where(var_752, var_720, var_777);
                        var_786 = wp::where(var_752, var_739, var_778);
                        var_787 = wp::where(var_752, var_740, var_779);
                    }
                    var_788 = wp::where(var_743, var_780, var_685);
                    var_789 = wp::where(var_743, var_781, var_686);
                    var_790 = wp::where(var_743, var_782, var_687);
                    var_791 = wp::where(var_743, var_783, var_688);
                    var_792 = wp::where(var_743, var_784, var_706);
                    var_793 = wp::where(var_743, var_785, var_720);
                    var_794 = wp::where(var_743, var_786, var_739);
                    var_795 = wp::where(var_743, var_787, var_740);
                    var_796 = wp::where(var_743, var_748, var_128);
                    var_797 = wp::where(var_743, var_750, var_130);
                    var_798 = wp::where(var_743, var_751, var_131);
                    wp::assign(var_685, var_788);
                    wp::assign(var_686, var_789);
                    wp::assign(var_687, var_790);
                    wp::assign(var_688, var_791);
                    wp::assign(var_706, var_792);
                    wp::assign(var_720, var_793);
                    wp::assign(var_739, var_794);
                    wp::assign(var_740, var_795);
                    wp::assign(var_128, var_796);
                    wp::assign(var_130, var_797);
                    wp::assign(var_131, var_798);
                    goto start_for_14;
                end_for_14:;
            }
            var_799 = wp::where(var_732, var_739, var_697);
            var_800 = wp::where(var_732, var_740, var_698);
            var_801 = wp::where(var_732, var_742, var_699);
        }
        var_802 = wp::where(var_725, var_728, var_685);
        var_803 = wp::where(var_725, var_729, var_686);
        var_804 = wp::where(var_725, var_730, var_687);
        var_805 = wp::where(var_725, var_731, var_688);
        var_806 = wp::where(var_725, var_697, var_799);
        var_807 = wp::where(var_725, var_698, var_800);
        var_808 = wp::where(var_725, var_699, var_801);
        // ya = yb                                                                            <L 570>
        var_809 = wp::copy(var_713);
        // da = db                                                                            <L 571>
        var_810 = wp::copy(var_714);
    }
    var_811 = wp::where(var_702, var_809, var_683);
    var_812 = wp::where(var_702, var_810, var_684);
    var_813 = wp::where(var_702, var_802, var_685);
    var_814 = wp::where(var_702, var_803, var_686);
    var_815 = wp::where(var_702, var_804, var_687);
    var_816 = wp::where(var_702, var_805, var_688);
    var_817 = wp::where(var_702, var_706, var_689);
    var_818 = wp::where(var_702, var_712, var_690);
    var_819 = wp::where(var_702, var_713, var_691);
    var_820 = wp::where(var_702, var_714, var_692);
    var_821 = wp::where(var_702, var_720, var_693);
    var_822 = wp::where(var_702, var_721, var_694);
    var_823 = wp::where(var_702, var_723, var_695);
    var_824 = wp::where(var_702, var_724, var_696);
    var_825 = wp::where(var_702, var_806, var_697);
    var_826 = wp::where(var_702, var_807, var_698);
    var_827 = wp::where(var_702, var_808, var_699);
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_829 = 0.0;
    var_830 = (var_813 < var_829);
    if (var_830) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_831 = wp::float(var_828);
        var_832 = wp::float(var_83);
        var_833 = wp::div(var_831, var_832);
        var_834 = wp::float64(var_833);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_836 = wp::add(var_828, var_835);
        var_837 = wp::float(var_836);
        var_838 = wp::float(var_83);
        var_839 = wp::div(var_837, var_838);
        var_840 = wp::float64(var_839);
        // yb = strains[j]                                                                    <L 534>
        var_841 = wp::extract(var_17, var_828);
        // db = slopes[j]                                                                     <L 535>
        var_842 = wp::extract(var_18, var_828);
        // sa = ya                                                                            <L 536>
        var_843 = wp::copy(var_811);
        // sb = yb                                                                            <L 537>
        var_844 = wp::copy(var_841);
        // if two_sided:                                                                      <L 538>
        var_845 = wp::copy(var_two_sided);
        if (var_845) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_846 = wp::abs(var_811);
            // sb = wp.abs(yb)                                                                <L 540>
            var_847 = wp::abs(var_841);
        }
        var_848 = wp::where(var_845, var_846, var_843);
        var_849 = wp::where(var_845, var_847, var_844);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_850 = wp::sub(var_840, var_834);
        var_851 = interpolated_peak_0(var_811, var_812, var_841, var_842, var_850, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_852 = wp::max(var_848, var_849);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_854 = (var_849 >= var_critical);
        var_853 = var_854;
        if (var_853) {
            var_855 = (var_851 <= var_849);
            var_853 = var_853 && var_855;
        }
        if (var_853) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_856 = wp::copy(var_834);
            // hi = tb                                                                        <L 545>
            var_857 = wp::copy(var_840);
            // g_lo = sa - critical                                                           <L 546>
            var_858 = wp::sub(var_848, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_859 = wp::sub(var_849, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_861 = (var_849 >= var_critical);
            var_860 = var_861;
            if (!var_860) {
                var_862 = 2.0;
                var_863 = wp::sub(var_851, var_852);
                var_864 = wp::mul(var_862, var_863);
                var_865 = wp::add(var_852, var_864);
                var_866 = (var_865 >= var_critical);
                var_860 = var_860 || var_866;
            }
            if (var_860) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_867 = sample_coefficients_0(var_samples, var_r, var_828, var_m);
                // w = fine                                                                   <L 551>
                var_868 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_869 = 0;
                start_for_16:;
                    if (var_869 >= 1024) goto end_for_16;
                    var_870 = var_869;
                    var_869 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_872 = 0.0;
                    var_873 = (var_813 < var_872);
                    var_871 = var_873;
                    if (var_871) {
                        var_874 = (var_834 < var_840);
                        var_871 = var_871 && var_874;
                    }
                    if (var_871) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_875 = wp::add(var_834, var_868);
                        var_876 = wp::min(var_875, var_840);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_877 = wp::mul(var_876, var_z);
                        var_878 = series_at_0(var_877, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_879 = series_strain_0(var_878, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_881 = (var_879 >= var_critical);
                        var_880 = var_881;
                        if (var_880) {
                            var_882 = wp::sub(var_876, var_834);
                            var_883 = (var_882 <= var_72);
                            var_880 = var_880 && var_883;
                        }
                        if (var_880) {
                            // lo = ta                                                        <L 558>
                            var_884 = wp::copy(var_834);
                            // hi = tq                                                        <L 559>
                            var_885 = wp::copy(var_876);
                            // g_lo = sa - critical                                           <L 560>
                            var_886 = wp::sub(var_848, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_887 = wp::sub(var_879, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_889 = (var_879 < var_critical);
                            var_888 = var_889;
                            if (var_888) {
                                var_891 = wp::sub(var_876, var_834);
                                var_892 = (var_891 <= var_72);
                                var_890 = var_892;
                                if (!var_890) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_893 = wp::mul(var_834, var_z);
                                    var_894 = wp::mul(var_876, var_z);
                                    var_895 = variation_bound_0(var_867, var_878, var_893, var_894, var_0, var_m, var_tolerance);
                                    var_896 = wp::add(var_848, var_895);
                                    var_897 = (var_896 < var_critical);
                                    var_890 = var_890 || var_897;
                                }
                                var_888 = var_888 && var_890;
                            }
                            if (var_888) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_898 = wp::copy(var_876);
                                // ca = cq                                                    <L 565>
                                var_899 = wp::copy(var_878);
                                // sa = sq                                                    <L 566>
                                var_900 = wp::copy(var_879);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_901 = 2.0;
                                var_902 = wp::mul(var_901, var_868);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_903 = wp::copy(var_70);
                            }
                            var_904 = wp::where(var_888, var_898, var_834);
                            var_905 = wp::where(var_888, var_900, var_848);
                            var_906 = wp::where(var_888, var_899, var_867);
                            var_907 = wp::where(var_888, var_902, var_903);
                        }
                        var_908 = wp::where(var_880, var_884, var_813);
                        var_909 = wp::where(var_880, var_885, var_814);
                        var_910 = wp::where(var_880, var_886, var_815);
                        var_911 = wp::where(var_880, var_887, var_816);
                        var_912 = wp::where(var_880, var_834, var_904);
                        var_913 = wp::where(var_880, var_848, var_905);
                        var_914 = wp::where(var_880, var_867, var_906);
                        var_915 = wp::where(var_880, var_868, var_907);
                    }
                    var_916 = wp::where(var_871, var_908, var_813);
                    var_917 = wp::where(var_871, var_909, var_814);
                    var_918 = wp::where(var_871, var_910, var_815);
                    var_919 = wp::where(var_871, var_911, var_816);
                    var_920 = wp::where(var_871, var_912, var_834);
                    var_921 = wp::where(var_871, var_913, var_848);
                    var_922 = wp::where(var_871, var_914, var_867);
                    var_923 = wp::where(var_871, var_915, var_868);
                    var_924 = wp::where(var_871, var_876, var_128);
                    var_925 = wp::where(var_871, var_878, var_130);
                    var_926 = wp::where(var_871, var_879, var_131);
                    wp::assign(var_813, var_916);
                    wp::assign(var_814, var_917);
                    wp::assign(var_815, var_918);
                    wp::assign(var_816, var_919);
                    wp::assign(var_834, var_920);
                    wp::assign(var_848, var_921);
                    wp::assign(var_867, var_922);
                    wp::assign(var_868, var_923);
                    wp::assign(var_128, var_924);
                    wp::assign(var_130, var_925);
                    wp::assign(var_131, var_926);
                    goto start_for_16;
                end_for_16:;
            }
            var_927 = wp::where(var_860, var_867, var_825);
            var_928 = wp::where(var_860, var_868, var_826);
            var_929 = wp::where(var_860, var_870, var_827);
        }
        var_930 = wp::where(var_853, var_856, var_813);
        var_931 = wp::where(var_853, var_857, var_814);
        var_932 = wp::where(var_853, var_858, var_815);
        var_933 = wp::where(var_853, var_859, var_816);
        var_934 = wp::where(var_853, var_825, var_927);
        var_935 = wp::where(var_853, var_826, var_928);
        var_936 = wp::where(var_853, var_827, var_929);
        // ya = yb                                                                            <L 570>
        var_937 = wp::copy(var_841);
        // da = db                                                                            <L 571>
        var_938 = wp::copy(var_842);
    }
    var_939 = wp::where(var_830, var_937, var_811);
    var_940 = wp::where(var_830, var_938, var_812);
    var_941 = wp::where(var_830, var_930, var_813);
    var_942 = wp::where(var_830, var_931, var_814);
    var_943 = wp::where(var_830, var_932, var_815);
    var_944 = wp::where(var_830, var_933, var_816);
    var_945 = wp::where(var_830, var_834, var_817);
    var_946 = wp::where(var_830, var_840, var_818);
    var_947 = wp::where(var_830, var_841, var_819);
    var_948 = wp::where(var_830, var_842, var_820);
    var_949 = wp::where(var_830, var_848, var_821);
    var_950 = wp::where(var_830, var_849, var_822);
    var_951 = wp::where(var_830, var_851, var_823);
    var_952 = wp::where(var_830, var_852, var_824);
    var_953 = wp::where(var_830, var_934, var_825);
    var_954 = wp::where(var_830, var_935, var_826);
    var_955 = wp::where(var_830, var_936, var_827);
    // if lo < wp.float64(0.0):                                                               <L 531>
    var_957 = 0.0;
    var_958 = (var_941 < var_957);
    if (var_958) {
        // ta = wp.float64(float(j) / float(SAMPLES))                                         <L 532>
        var_959 = wp::float(var_956);
        var_960 = wp::float(var_83);
        var_961 = wp::div(var_959, var_960);
        var_962 = wp::float64(var_961);
        // tb = wp.float64(float(j + 1) / float(SAMPLES))                                     <L 533>
        var_964 = wp::add(var_956, var_963);
        var_965 = wp::float(var_964);
        var_966 = wp::float(var_83);
        var_967 = wp::div(var_965, var_966);
        var_968 = wp::float64(var_967);
        // yb = strains[j]                                                                    <L 534>
        var_969 = wp::extract(var_17, var_956);
        // db = slopes[j]                                                                     <L 535>
        var_970 = wp::extract(var_18, var_956);
        // sa = ya                                                                            <L 536>
        var_971 = wp::copy(var_939);
        // sb = yb                                                                            <L 537>
        var_972 = wp::copy(var_969);
        // if two_sided:                                                                      <L 538>
        var_973 = wp::copy(var_two_sided);
        if (var_973) {
            // sa = wp.abs(ya)                                                                <L 539>
            var_974 = wp::abs(var_939);
            // sb = wp.abs(yb)                                                                <L 540>
            var_975 = wp::abs(var_969);
        }
        var_976 = wp::where(var_973, var_974, var_971);
        var_977 = wp::where(var_973, var_975, var_972);
        // peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)                       <L 541>
        var_978 = wp::sub(var_968, var_962);
        var_979 = interpolated_peak_0(var_939, var_940, var_969, var_970, var_978, var_two_sided);
        // edge = wp.max(sa, sb)                                                              <L 542>
        var_980 = wp::max(var_976, var_977);
        // if sb >= critical and peak <= sb:                                                  <L 543>
        var_982 = (var_977 >= var_critical);
        var_981 = var_982;
        if (var_981) {
            var_983 = (var_979 <= var_977);
            var_981 = var_981 && var_983;
        }
        if (var_981) {
            // lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch       <L 544>
            var_984 = wp::copy(var_962);
            // hi = tb                                                                        <L 545>
            var_985 = wp::copy(var_968);
            // g_lo = sa - critical                                                           <L 546>
            var_986 = wp::sub(var_976, var_critical);
            // g_hi = sb - critical                                                           <L 547>
            var_987 = wp::sub(var_977, var_critical);
        }
        else {
            // elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:       <L 548>
            var_989 = (var_977 >= var_critical);
            var_988 = var_989;
            if (!var_988) {
                var_990 = 2.0;
                var_991 = wp::sub(var_979, var_980);
                var_992 = wp::mul(var_990, var_991);
                var_993 = wp::add(var_980, var_992);
                var_994 = (var_993 >= var_critical);
                var_988 = var_988 || var_994;
            }
            if (var_988) {
                // ca = sample_coefficients(samples, r, j, m)                                 <L 550>
                var_995 = sample_coefficients_0(var_samples, var_r, var_956, var_m);
                // w = fine                                                                   <L 551>
                var_996 = wp::copy(var_70);
                // for _ in range(MARCH_GUARD):                                               <L 552>
                var_997 = 0;
                start_for_18:;
                    if (var_997 >= 1024) goto end_for_18;
                    var_998 = var_997;
                    var_997 += 1;
                    // if lo < wp.float64(0.0) and ta < tb:                                   <L 553>
                    var_1000 = 0.0;
                    var_1001 = (var_941 < var_1000);
                    var_999 = var_1001;
                    if (var_999) {
                        var_1002 = (var_962 < var_968);
                        var_999 = var_999 && var_1002;
                    }
                    if (var_999) {
                        // tq = wp.min(ta + w, tb)                                            <L 554>
                        var_1003 = wp::add(var_962, var_996);
                        var_1004 = wp::min(var_1003, var_968);
                        // cq = series_at(tq * z, m)                                          <L 555>
                        var_1005 = wp::mul(var_1004, var_z);
                        var_1006 = series_at_0(var_1005, var_m);
                        // sq = series_strain(cq, strain_terms, m, two_sided)                 <L 556>
                        var_1007 = series_strain_0(var_1006, var_0, var_m, var_two_sided);
                        // if sq >= critical and tq - ta <= piece:                            <L 557>
                        var_1009 = (var_1007 >= var_critical);
                        var_1008 = var_1009;
                        if (var_1008) {
                            var_1010 = wp::sub(var_1004, var_962);
                            var_1011 = (var_1010 <= var_72);
                            var_1008 = var_1008 && var_1011;
                        }
                        if (var_1008) {
                            // lo = ta                                                        <L 558>
                            var_1012 = wp::copy(var_962);
                            // hi = tq                                                        <L 559>
                            var_1013 = wp::copy(var_1004);
                            // g_lo = sa - critical                                           <L 560>
                            var_1014 = wp::sub(var_976, var_critical);
                            // g_hi = sq - critical                                           <L 561>
                            var_1015 = wp::sub(var_1007, var_critical);
                        }
                        else {
                            // elif sq < critical and (tq - ta <= piece or sa + variation_bound(       <L 562>
                            var_1017 = (var_1007 < var_critical);
                            var_1016 = var_1017;
                            if (var_1016) {
                                var_1019 = wp::sub(var_1004, var_962);
                                var_1020 = (var_1019 <= var_72);
                                var_1018 = var_1020;
                                if (!var_1018) {
                                    // ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):       <L 563>
                                    var_1021 = wp::mul(var_962, var_z);
                                    var_1022 = wp::mul(var_1004, var_z);
                                    var_1023 = variation_bound_0(var_995, var_1006, var_1021, var_1022, var_0, var_m, var_tolerance);
                                    var_1024 = wp::add(var_976, var_1023);
                                    var_1025 = (var_1024 < var_critical);
                                    var_1018 = var_1018 || var_1025;
                                }
                                var_1016 = var_1016 && var_1018;
                            }
                            if (var_1016) {
                                // ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one       <L 564>
                                var_1026 = wp::copy(var_1004);
                                // ca = cq                                                    <L 565>
                                var_1027 = wp::copy(var_1006);
                                // sa = sq                                                    <L 566>
                                var_1028 = wp::copy(var_1007);
                                // w = wp.float64(2.0) * w                                    <L 567>
                                var_1029 = 2.0;
                                var_1030 = wp::mul(var_1029, var_996);
                            }
                            else {
                                // w = fine                                                   <L 569>
                                var_1031 = wp::copy(var_70);
                            }
                            var_1032 = wp::where(var_1016, var_1026, var_962);
                            var_1033 = wp::where(var_1016, var_1028, var_976);
                            var_1034 = wp::where(var_1016, var_1027, var_995);
                            var_1035 = wp::where(var_1016, var_1030, var_1031);
                        }
                        var_1036 = wp::where(var_1008, var_1012, var_941);
                        var_1037 = wp::where(var_1008, var_1013, var_942);
                        var_1038 = wp::where(var_1008, var_1014, var_943);
                        var_1039 = wp::where(var_1008, var_1015, var_944);
                        var_1040 = wp::where(var_1008, var_962, var_1032);
                        var_1041 = wp::where(var_1008, var_976, var_1033);
                        var_1042 = wp::where(var_1008, var_995, var_1034);
                        var_1043 = wp::where(var_1008, var_996, var_1035);
                    }
                    var_1044 = wp::where(var_999, var_1036, var_941);
                    var_1045 = wp::where(var_999, var_1037, var_942);
                    var_1046 = wp::where(var_999, var_1038, var_943);
                    var_1047 = wp::where(var_999, var_1039, var_944);
                    var_1048 = wp::where(var_999, var_1040, var_962);
                    var_1049 = wp::where(var_999, var_1041, var_976);
                    var_1050 = wp::where(var_999, var_1042, var_995);
                    var_1051 = wp::where(var_999, var_1043, var_996);
                    var_1052 = wp::where(var_999, var_1004, var_128);
                    var_1053 = wp::where(var_999, var_1006, var_130);
                    var_1054 = wp::where(var_999, var_1007, var_131);
                    wp::assign(var_941, var_1044);
                    wp::assign(var_942, var_1045);
                    wp::assign(var_943, var_1046);
                    wp::assign(var_944, var_1047);
                    wp::assign(var_962, var_1048);
                    wp::assign(var_976, var_1049);
                    wp::assign(var_995, var_1050);
                    wp::assign(var_996, var_1051);
                    wp::assign(var_128, var_1052);
                    wp::assign(var_130, var_1053);
                    wp::assign(var_131, var_1054);
                    goto start_for_18;
                end_for_18:;
            }
            var_1055 = wp::where(var_988, var_995, var_953);
            var_1056 = wp::where(var_988, var_996, var_954);
            var_1057 = wp::where(var_988, var_998, var_955);
        }
        var_1058 = wp::where(var_981, var_984, var_941);
        var_1059 = wp::where(var_981, var_985, var_942);
        var_1060 = wp::where(var_981, var_986, var_943);
        var_1061 = wp::where(var_981, var_987, var_944);
        var_1062 = wp::where(var_981, var_953, var_1055);
        var_1063 = wp::where(var_981, var_954, var_1056);
        var_1064 = wp::where(var_981, var_955, var_1057);
        // ya = yb                                                                            <L 570>
        var_1065 = wp::copy(var_969);
        // da = db                                                                            <L 571>
        var_1066 = wp::copy(var_970);
    }
    var_1067 = wp::where(var_958, var_1065, var_939);
    var_1068 = wp::where(var_958, var_1066, var_940);
    var_1069 = wp::where(var_958, var_1058, var_941);
    var_1070 = wp::where(var_958, var_1059, var_942);
    var_1071 = wp::where(var_958, var_1060, var_943);
    var_1072 = wp::where(var_958, var_1061, var_944);
    var_1073 = wp::where(var_958, var_962, var_945);
    var_1074 = wp::where(var_958, var_968, var_946);
    var_1075 = wp::where(var_958, var_969, var_947);
    var_1076 = wp::where(var_958, var_970, var_948);
    var_1077 = wp::where(var_958, var_976, var_949);
    var_1078 = wp::where(var_958, var_977, var_950);
    var_1079 = wp::where(var_958, var_979, var_951);
    var_1080 = wp::where(var_958, var_980, var_952);
    var_1081 = wp::where(var_958, var_1062, var_953);
    var_1082 = wp::where(var_958, var_1063, var_954);
    var_1083 = wp::where(var_958, var_1064, var_955);
    // sa = ya  # the step's end (theta = 1)                                                  <L 572>
    var_1084 = wp::copy(var_1067);
    // if two_sided:                                                                          <L 573>
    var_1085 = wp::copy(var_two_sided);
    if (var_1085) {
        // sa = wp.abs(ya)                                                                    <L 574>
        var_1086 = wp::abs(var_1067);
    }
    var_1087 = wp::where(var_1085, var_1086, var_1084);
    // if lo >= wp.float64(0.0):                                                              <L 575>
    var_1088 = 0.0;
    var_1089 = (var_1069 >= var_1088);
    if (var_1089) {
        // kept = int(0)  # which end the last update kept (Illinois halves the stale end's value)       <L 576>
        var_1091 = wp::int(var_1090);
        // for _ in range(60):                                                                <L 577>
        var_1093 = wp::range(var_1092);
        start_for_20:;
            if (iter_cmp(var_1093) == 0) goto end_for_20;
            var_1094 = wp::iter_next(var_1093);
            // if g_hi <= resolution or hi - lo <= wp.float64(1e-12):                         <L 578>
            var_1096 = (var_1072 <= var_resolution);
            var_1095 = var_1096;
            if (!var_1095) {
                var_1097 = wp::sub(var_1070, var_1069);
                var_1098 = 1e-12;
                var_1099 = (var_1097 <= var_1098);
                var_1095 = var_1095 || var_1099;
            }
            if (var_1095) {
                // break                                                                      <L 579>
                goto end_for_20;
            }
            // mid = (lo * g_hi - hi * g_lo) / (g_hi - g_lo)                                  <L 580>
            var_1100 = wp::mul(var_1069, var_1072);
            var_1101 = wp::mul(var_1070, var_1071);
            var_1102 = wp::sub(var_1100, var_1101);
            var_1103 = wp::sub(var_1072, var_1071);
            var_1104 = wp::div(var_1102, var_1103);
            // if mid <= lo or mid >= hi:                                                     <L 581>
            var_1106 = (var_1104 <= var_1069);
            var_1105 = var_1106;
            if (!var_1105) {
                var_1107 = (var_1104 >= var_1070);
                var_1105 = var_1105 || var_1107;
            }
            if (var_1105) {
                // mid = wp.float64(0.5) * (lo + hi)                                          <L 582>
                var_1108 = 0.5;
                var_1109 = wp::add(var_1069, var_1070);
                var_1110 = wp::mul(var_1108, var_1109);
            }
            var_1111 = wp::where(var_1105, var_1110, var_1104);
            // g_mid = series_strain(series_at(mid * z, m), strain_terms, m, two_sided) - critical       <L 583>
            var_1112 = wp::mul(var_1111, var_z);
            var_1113 = series_at_0(var_1112, var_m);
            var_1114 = series_strain_0(var_1113, var_0, var_m, var_two_sided);
            var_1115 = wp::sub(var_1114, var_critical);
            // if g_mid >= wp.float64(0.0):                                                   <L 584>
            var_1116 = 0.0;
            var_1117 = (var_1115 >= var_1116);
            if (var_1117) {
                // hi = mid                                                                   <L 585>
                var_1118 = wp::copy(var_1111);
                // g_hi = g_mid                                                               <L 586>
                var_1119 = wp::copy(var_1115);
                // if kept == 1:                                                              <L 587>
                var_1121 = (var_1091 == var_1120);
                if (var_1121) {
                    // g_lo = wp.float64(0.5) * g_lo                                          <L 588>
                    var_1122 = 0.5;
                    var_1123 = wp::mul(var_1122, var_1071);
                }
                var_1124 = wp::where(var_1121, var_1123, var_1071);
                // kept = 1                                                                   <L 589>
            }
            else {
                // lo = mid                                                                   <L 591>
                var_1126 = wp::copy(var_1111);
                // g_lo = g_mid                                                               <L 592>
                var_1127 = wp::copy(var_1115);
                // if kept == -1:                                                             <L 593>
                var_1129 = (var_1091 == var_1128);
                if (var_1129) {
                    // g_hi = wp.float64(0.5) * g_hi                                          <L 594>
                    var_1130 = 0.5;
                    var_1131 = wp::mul(var_1130, var_1072);
                }
                var_1132 = wp::where(var_1129, var_1131, var_1072);
                // kept = -1                                                                  <L 595>
            }
            var_1134 = wp::where(var_1117, var_1069, var_1126);
            var_1135 = wp::where(var_1117, var_1118, var_1070);
            var_1136 = wp::where(var_1117, var_1124, var_1127);
            var_1137 = wp::where(var_1117, var_1119, var_1132);
            var_1138 = wp::where(var_1117, var_1125, var_1133);
            wp::assign(var_1069, var_1134);
            wp::assign(var_1070, var_1135);
            wp::assign(var_1071, var_1136);
            wp::assign(var_1072, var_1137);
            wp::assign(var_1091, var_1138);
            goto start_for_20;
        end_for_20:;
        // return wp.vec2(wp.float32(hi), wp.float32(1.0))                                    <L 596>
        var_1139 = wp::float32(var_1070);
        var_1141 = wp::float32(var_1140);
        var_1142 = wp::vec_t<2, wp::float32>(var_1139, var_1141);
        return var_1142;
    }
    var_1143 = wp::where(var_1089, var_1094, var_1083);
    // end = sa  # the step's end (theta = 1)                                                 <L 597>
    var_1144 = wp::copy(var_1087);
    // return wp.vec2(wp.float32(2.0), wp.where(end >= threshold, wp.float32(1.0), wp.float32(0.0)))       <L 598>
    var_1146 = wp::float32(var_1145);
    var_1147 = (var_1144 >= var_threshold);
    var_1149 = wp::float32(var_1148);
    var_1151 = wp::float32(var_1150);
    var_1152 = wp::where(var_1147, var_1149, var_1151);
    var_1153 = wp::vec_t<2, wp::float32>(var_1146, var_1152);
    return var_1153;
}


// /work/main/warpcrack/window/chebyshev.py:601
static wp::vec_t<2, wp::float32> chebyshev_crossings_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_bound,
    wp::int32 var_m,
    wp::float64 var_z,
    DeviceBreakRule_568f7c6a var_rule,
    wp::float32 var_slack,
    wp::float64 var_series_tolerance)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    wp::float32* var_2;
    wp::float64 var_3;
    wp::float32 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::float32* var_7;
    wp::float64 var_8;
    wp::float32 var_9;
    wp::float64 var_10;
    wp::float32* var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float64 var_14;
    wp::int32* var_15;
    wp::int32 var_16;
    wp::int32 var_17;
    const wp::float32 var_18 = 2.0;
    wp::float32 var_19;
    const wp::float32 var_20 = 0.0;
    wp::float32 var_21;
    wp::int32* var_22;
    wp::int32 var_23;
    wp::int32 var_24;
    wp::int32* var_25;
    wp::int32 var_26;
    wp::int32 var_27;
    wp::int32* var_28;
    wp::int32 var_29;
    wp::int32 var_30;
    wp::int32* var_31;
    wp::int32 var_32;
    wp::int32 var_33;
    wp::int32* var_34;
    wp::int32* var_35;
    wp::int32 var_36;
    wp::int32 var_37;
    wp::int32 var_38;
    wp::int32* var_39;
    const wp::int32 var_40 = 1;
    wp::int32 var_41;
    wp::int32 var_42;
    wp::int32* var_43;
    wp::range_t var_44;
    wp::int32 var_45;
    wp::int32 var_46;
    wp::int32 var_47;
    wp::int32* var_48;
    wp::int32* var_49;
    wp::range_t var_50;
    wp::int32 var_51;
    wp::int32 var_52;
    wp::int32 var_53;
    wp::int32 var_54;
    wp::int32 var_55;
    wp::uint8* var_56;
    wp::uint8 var_57;
    const wp::int32 var_58 = 1;
    wp::uint8 var_59;
    bool var_60;
    const wp::int32 var_61 = 1;
    wp::int32 var_62;
    bool var_63;
    const wp::uint8 var_64 = 1;
    wp::uint8 var_65;
    const wp::int32 var_66 = 0;
    wp::uint8 var_67;
    bool var_68;
    const wp::int32 var_69 = 1;
    bool var_70;
    wp::int32 var_71;
    wp::float32* var_72;
    wp::int32 var_73;
    wp::int32 var_74;
    wp::float32* var_75;
    wp::float32 var_76;
    const wp::int32 var_77 = 1;
    wp::float32 var_78;
    const wp::int32 var_79 = 1;
    wp::float32 var_80;
    bool var_81;
    const wp::float32 var_82 = 0.0;
    wp::float32 var_83;
    wp::int32 var_84;
    wp::float32* var_85;
    wp::int32 var_86;
    wp::int32 var_87;
    wp::float32* var_88;
    wp::float32 var_89;
    const wp::int32 var_90 = 1;
    wp::float32 var_91;
    const wp::int32 var_92 = 1;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    bool var_96;
    wp::int32 var_97;
    const bool var_98 = false;
    wp::float64 var_99;
    wp::vec_t<2, wp::float32> var_100;
    const wp::int32 var_101 = 0;
    wp::float32 var_102;
    wp::float32 var_103;
    const wp::int32 var_104 = 1;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::float32 var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    wp::float32 var_112;
    wp::int32* var_113;
    bool var_114;
    wp::int32 var_115;
    bool var_116;
    wp::int32 var_117;
    wp::uint8* var_118;
    const wp::uint8 var_119 = 2;
    wp::uint8 var_120;
    const wp::int32 var_121 = 1;
    wp::uint8 var_122;
    const wp::int32 var_123 = 0;
    wp::uint8 var_124;
    bool var_125;
    const wp::int32 var_126 = 0;
    bool var_127;
    wp::int32 var_128;
    wp::int32 var_129;
    wp::float32* var_130;
    wp::int32 var_131;
    wp::float32* var_132;
    wp::float32 var_133;
    const wp::int32 var_134 = 1;
    wp::float32 var_135;
    const wp::int32 var_136 = 1;
    wp::float32 var_137;
    wp::float32 var_138;
    bool var_139;
    const wp::float32 var_140 = 0.0;
    wp::float32 var_141;
    wp::float32 var_142;
    wp::int32 var_143;
    wp::float32* var_144;
    wp::int32 var_145;
    wp::int32 var_146;
    wp::float32* var_147;
    wp::float32 var_148;
    const wp::int32 var_149 = 1;
    wp::float32 var_150;
    const wp::int32 var_151 = 1;
    wp::float32 var_152;
    wp::float32 var_153;
    wp::float32 var_154;
    bool var_155;
    wp::int32 var_156;
    const bool var_157 = true;
    wp::float64 var_158;
    wp::vec_t<2, wp::float32> var_159;
    const wp::int32 var_160 = 0;
    wp::float32 var_161;
    wp::float32 var_162;
    const wp::int32 var_163 = 1;
    wp::float32 var_164;
    wp::float32 var_165;
    wp::float32 var_166;
    wp::float32 var_167;
    wp::vec_t<2, wp::float32> var_168;
    wp::float32 var_169;
    wp::float32 var_170;
    wp::vec_t<2, wp::float32> var_171;
    wp::float32 var_172;
    wp::float32 var_173;
    wp::float32 var_174;
    wp::vec_t<2, wp::float32> var_175;
    wp::float32 var_176;
    wp::float32 var_177;
    wp::float32 var_178;
    wp::vec_t<2, wp::float32> var_179;
    wp::vec_t<2, wp::float32> var_180;
    //---------
    // forward
    // def chebyshev_crossings(                                                               <L 602>
    // threshold = break_threshold(rule)                                                      <L 622>
    var_0 = break_threshold_0(var_rule);
    // watch = threshold - slack                                                              <L 623>
    var_1 = wp::sub(var_0, var_slack);
    // critical = wp.float64(rule.strain_critical)                                            <L 624>
    var_2 = &((var_rule).strain_critical);
    var_4 = wp::load(var_2);
    var_3 = wp::float64(var_4);
    // band = wp.float64(threshold)                                                           <L 625>
    var_5 = wp::float64(var_0);
    // resolution = wp.float64(0.25) * wp.float64(rule.strain_tolerance)                      <L 626>
    var_6 = 0.25;
    var_7 = &((var_rule).strain_tolerance);
    var_9 = wp::load(var_7);
    var_8 = wp::float64(var_9);
    var_10 = wp::mul(var_6, var_8);
    // inv_spacing = rule.inv_spacing                                                         <L 627>
    var_11 = &((var_rule).inv_spacing);
    var_13 = wp::load(var_11);
    var_12 = wp::copy(var_13);
    // inv_d = wp.float64(inv_spacing)                                                        <L 628>
    var_14 = wp::float64(var_12);
    // breakable_row = rule.breakable_row                                                     <L 629>
    var_15 = &((var_rule).breakable_row);
    var_17 = wp::load(var_15);
    var_16 = wp::copy(var_17);
    // crossing = wp.float32(2.0)                                                             <L 630>
    var_19 = wp::float32(var_18);
    // at_critical = wp.float32(0.0)                                                          <L 631>
    var_21 = wp::float32(var_20);
    // r = w.r                                                                                <L 632>
    var_22 = &((var_w).r);
    var_24 = wp::load(var_22);
    var_23 = wp::copy(var_24);
    // rows = w.rows                                                                          <L 633>
    var_25 = &((var_w).rows);
    var_27 = wp::load(var_25);
    var_26 = wp::copy(var_27);
    // sj = w.sj                                                                              <L 634>
    var_28 = &((var_w).sj);
    var_30 = wp::load(var_28);
    var_29 = wp::copy(var_30);
    // sk = w.sk                                                                              <L 635>
    var_31 = &((var_w).sk);
    var_33 = wp::load(var_31);
    var_32 = wp::copy(var_33);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 636>
    var_34 = &((var_w).first);
    var_35 = &((var_lanes).lane_col);
    var_37 = wp::load(var_34);
    var_38 = wp::load(var_35);
    var_36 = wp::add(var_37, var_38);
    var_39 = &((var_w).last);
    var_42 = wp::load(var_39);
    var_41 = wp::add(var_42, var_40);
    var_43 = &((var_lanes).col_lanes);
    var_45 = wp::load(var_43);
    var_44 = wp::range(var_36, var_41, var_45);
    start_for_0:;
        if (iter_cmp(var_44) == 0) goto end_for_0;
        var_46 = wp::iter_next(var_44);
        // cb = column_start(w, i)                                                            <L 637>
        var_47 = column_start_0(var_w, var_46);
        // for j in range(lanes.lane_row, rows, lanes.row_lanes):                             <L 638>
        var_48 = &((var_lanes).lane_row);
        var_49 = &((var_lanes).row_lanes);
        var_51 = wp::load(var_48);
        var_52 = wp::load(var_49);
        var_50 = wp::range(var_51, var_26, var_52);
        start_for_2:;
            if (iter_cmp(var_50) == 0) goto end_for_2;
            var_53 = wp::iter_next(var_50);
            // e = cb + j * sj                                                                <L 639>
            var_54 = wp::mul(var_53, var_29);
            var_55 = wp::add(var_47, var_54);
            // b = window_bonds[e]                                                            <L 640>
            var_56 = wp::address(var_window_bonds, var_55);
            var_59 = wp::load(var_56, var_window_bonds, var_58);
            var_57 = wp::copy(var_59);
            // if j + 1 < rows and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):       <L 641>
            var_62 = wp::add(var_53, var_61);
            var_63 = (var_62 < var_26);
            var_60 = var_63;
            if (var_60) {
                var_65 = wp::bit_and(var_57, var_64);
                var_67 = wp::uint8(var_66);
                var_68 = (var_65 != var_67);
                var_60 = var_60 && var_68;
            }
            if (var_60) {
                var_70 = is_breakable_0(var_53, var_69, var_16);
                var_60 = var_60 && var_70;
            }
            if (var_60) {
                // s0 = spring_strain(scratch[base + e], scratch[base + e + sj], inv_spacing)       <L 642>
                var_71 = wp::add(var_base, var_55);
                var_72 = wp::address(var_scratch, var_71);
                var_73 = wp::add(var_base, var_55);
                var_74 = wp::add(var_73, var_29);
                var_75 = wp::address(var_scratch, var_74);
                var_78 = wp::load(var_72, var_scratch, var_77);
                var_80 = wp::load(var_75, var_scratch, var_79);
                var_76 = spring_strain_0(var_78, var_80, var_12);
                // if s0 >= threshold:                                                        <L 643>
                var_81 = (var_76 >= var_0);
                if (var_81) {
                    // crossing = wp.float32(0.0)                                             <L 644>
                    var_83 = wp::float32(var_82);
                }
                else {
                    // elif s0 + (scratch[bound + e] + scratch[bound + e + sj]) * inv_spacing >= watch:       <L 645>
                    var_84 = wp::add(var_bound, var_55);
                    var_85 = wp::address(var_scratch, var_84);
                    var_86 = wp::add(var_bound, var_55);
                    var_87 = wp::add(var_86, var_29);
                    var_88 = wp::address(var_scratch, var_87);
                    var_91 = wp::load(var_85, var_scratch, var_90);
                    var_93 = wp::load(var_88, var_scratch, var_92);
                    var_89 = wp::add(var_91, var_93);
                    var_94 = wp::mul(var_89, var_12);
                    var_95 = wp::add(var_76, var_94);
                    var_96 = (var_95 >= var_1);
                    if (var_96) {
                        // found = first_crossing(scratch, samples, r, e, e + sj, base, section, m, z, False,       <L 646>
                        var_97 = wp::add(var_55, var_29);
                        // wp.float64(s0), critical, band, inv_d, resolution, series_tolerance)       <L 647>
                        var_99 = wp::float64(var_76);
                        var_100 = first_crossing_0(var_scratch, var_samples, var_23, var_55, var_97, var_base, var_section, var_m, var_z, var_98, var_99, var_3, var_5, var_14, var_10, var_series_tolerance);
                        // crossing = wp.min(crossing, found[0])                              <L 648>
                        var_102 = wp::extract(var_100, var_101);
                        var_103 = wp::min(var_19, var_102);
                        // at_critical = wp.max(at_critical, found[1])                        <L 649>
                        var_105 = wp::extract(var_100, var_104);
                        var_106 = wp::max(var_21, var_105);
                    }
                    var_107 = wp::where(var_96, var_103, var_19);
                    var_108 = wp::where(var_96, var_106, var_21);
                }
                var_109 = wp::where(var_81, var_83, var_107);
                var_110 = wp::where(var_81, var_21, var_108);
            }
            var_111 = wp::where(var_60, var_109, var_19);
            var_112 = wp::where(var_60, var_110, var_21);
            // if i > w.first:                                                                <L 650>
            var_113 = &((var_w).first);
            var_115 = wp::load(var_113);
            var_114 = (var_46 > var_115);
            if (var_114) {
                // if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):       <L 651>
                var_117 = wp::sub(var_55, var_32);
                var_118 = wp::address(var_window_bonds, var_117);
                var_122 = wp::load(var_118, var_window_bonds, var_121);
                var_120 = wp::bit_and(var_122, var_119);
                var_124 = wp::uint8(var_123);
                var_125 = (var_120 != var_124);
                var_116 = var_125;
                if (var_116) {
                    var_127 = is_breakable_0(var_53, var_126, var_16);
                    var_116 = var_116 && var_127;
                }
                if (var_116) {
                    // s0 = spring_strain(scratch[base + e - sk], scratch[base + e], inv_spacing)       <L 652>
                    var_128 = wp::add(var_base, var_55);
                    var_129 = wp::sub(var_128, var_32);
                    var_130 = wp::address(var_scratch, var_129);
                    var_131 = wp::add(var_base, var_55);
                    var_132 = wp::address(var_scratch, var_131);
                    var_135 = wp::load(var_130, var_scratch, var_134);
                    var_137 = wp::load(var_132, var_scratch, var_136);
                    var_133 = spring_strain_0(var_135, var_137, var_12);
                    // if wp.abs(s0) >= threshold:                                            <L 653>
                    var_138 = wp::abs(var_133);
                    var_139 = (var_138 >= var_0);
                    if (var_139) {
                        // crossing = wp.float32(0.0)                                         <L 654>
                        var_141 = wp::float32(var_140);
                    }
                    else {
                        // elif wp.abs(s0) + (scratch[bound + e] + scratch[bound + e - sk]) * inv_spacing >= watch:       <L 655>
                        var_142 = wp::abs(var_133);
                        var_143 = wp::add(var_bound, var_55);
                        var_144 = wp::address(var_scratch, var_143);
                        var_145 = wp::add(var_bound, var_55);
                        var_146 = wp::sub(var_145, var_32);
                        var_147 = wp::address(var_scratch, var_146);
                        var_150 = wp::load(var_144, var_scratch, var_149);
                        var_152 = wp::load(var_147, var_scratch, var_151);
                        var_148 = wp::add(var_150, var_152);
                        var_153 = wp::mul(var_148, var_12);
                        var_154 = wp::add(var_142, var_153);
                        var_155 = (var_154 >= var_1);
                        if (var_155) {
                            // found = first_crossing(scratch, samples, r, e - sk, e, base, section, m, z, True,       <L 656>
                            var_156 = wp::sub(var_55, var_32);
                            // wp.float64(s0), critical, band, inv_d, resolution,             <L 657>
                            var_158 = wp::float64(var_133);
                            // series_tolerance)                                              <L 658>
                            var_159 = first_crossing_0(var_scratch, var_samples, var_23, var_156, var_55, var_base, var_section, var_m, var_z, var_157, var_158, var_3, var_5, var_14, var_10, var_series_tolerance);
                            // crossing = wp.min(crossing, found[0])                          <L 659>
                            var_161 = wp::extract(var_159, var_160);
                            var_162 = wp::min(var_111, var_161);
                            // at_critical = wp.max(at_critical, found[1])                    <L 660>
                            var_164 = wp::extract(var_159, var_163);
                            var_165 = wp::max(var_112, var_164);
                        }
                        var_166 = wp::where(var_155, var_162, var_111);
                        var_167 = wp::where(var_155, var_165, var_112);
                        var_168 = wp::where(var_155, var_159, var_100);
                    }
                    var_169 = wp::where(var_139, var_141, var_166);
                    var_170 = wp::where(var_139, var_112, var_167);
                    var_171 = wp::where(var_139, var_100, var_168);
                }
                var_172 = wp::where(var_116, var_169, var_111);
                var_173 = wp::where(var_116, var_170, var_112);
                var_174 = wp::where(var_116, var_133, var_76);
                var_175 = wp::where(var_116, var_171, var_100);
            }
            var_176 = wp::where(var_114, var_172, var_111);
            var_177 = wp::where(var_114, var_173, var_112);
            var_178 = wp::where(var_114, var_174, var_76);
            var_179 = wp::where(var_114, var_175, var_100);
            wp::assign(var_19, var_176);
            wp::assign(var_21, var_177);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
    // return wp.vec2(crossing, at_critical)                                                  <L 661>
    var_180 = wp::vec_t<2, wp::float32>(var_19, var_21);
    return var_180;
}


// /work/main/warpcrack/window/chebyshev.py:694
static wp::vec_t<25, wp::float32> break_coefficients_0(
    wp::array_t<wp::float64> var_series,
    wp::int32 var_r,
    wp::int32 var_m)
{
    //---------
    // primal vars
    wp::vec_t<25, wp::float32> var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::range_t var_3;
    wp::int32 var_4;
    const wp::int32 var_5 = 9;
    wp::float64* var_6;
    wp::float32 var_7;
    const wp::int32 var_8 = 3;
    wp::float64 var_9;
    //---------
    // forward
    // def break_coefficients(series: wp.array3d(dtype=wp.float64), r: int, m: int) -> order_vector:       <L 695>
    // c = order_vector()                                                                     <L 697>
    var_0 = wp::vec_t<25, wp::float32>();
    // for n in range(m + 1):                                                                 <L 698>
    var_2 = wp::add(var_m, var_1);
    var_3 = wp::range(var_2);
    start_for_0:;
        if (iter_cmp(var_3) == 0) goto end_for_0;
        var_4 = wp::iter_next(var_3);
        // c[n] = wp.float32(series[r, BREAK_ROW, n])                                         <L 699>
        var_6 = wp::address(var_series, var_r, var_5, var_4);
        var_9 = wp::load(var_6, var_series, var_8);
        var_7 = wp::float32(var_9);
        wp::assign_inplace(var_0, var_4, var_7);
        goto start_for_0;
    end_for_0:;
    // return c                                                                               <L 700>
    return var_0;
}


// /work/main/warpcrack/window/chebyshev.py:0
static wp::float32 combined_value_0(
    wp::array_t<wp::float32> var_values,
    wp::vec_t<25, wp::float32> var_c,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_e,
    wp::int32 var_m)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    wp::int32 var_2;
    wp::float32* var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 1;
    wp::float32 var_6;
    const wp::int32 var_7 = 0;
    bool var_8;
    const wp::int32 var_9 = 1;
    wp::float32 var_10;
    const wp::int32 var_11 = 3;
    wp::int32 var_12;
    wp::int32 var_13;
    wp::float32* var_14;
    wp::float32 var_15;
    const wp::int32 var_16 = 1;
    wp::float32 var_17;
    const wp::int32 var_18 = 4;
    wp::int32 var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 2;
    wp::int32 var_22;
    const wp::int32 var_23 = 1;
    wp::int32 var_24;
    bool var_25;
    wp::float32 var_26;
    wp::float32* var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 1;
    wp::float32 var_30;
    wp::float32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    wp::float32 var_34;
    wp::int32 var_35;
    wp::float32* var_36;
    wp::float32 var_37;
    const wp::int32 var_38 = 1;
    wp::float32 var_39;
    wp::float32 var_40;
    const wp::int32 var_41 = 2;
    wp::int32 var_42;
    wp::int32 var_43;
    const wp::int32 var_44 = 2;
    wp::int32 var_45;
    bool var_46;
    wp::float32 var_47;
    wp::float32* var_48;
    wp::float32 var_49;
    const wp::int32 var_50 = 1;
    wp::float32 var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    wp::float32 var_54;
    //---------
    // forward
    // def combined_value(values: wp.array(dtype=Any), c: order_vector, base: int, section: int, e: int, m: int):       <L 1>
    // even = c[0] * values[base + e]                                                         <L 4>
    var_1 = wp::extract(var_c, var_0);
    var_2 = wp::add(var_base, var_e);
    var_3 = wp::address(var_values, var_2);
    var_6 = wp::load(var_3, var_values, var_5);
    var_4 = wp::mul(var_1, var_6);
    // if m == 0:                                                                             <L 5>
    var_8 = (var_m == var_7);
    if (var_8) {
        // return even                                                                        <L 6>
        return var_4;
    }
    // odd = c[1] * values[3 * section + e]                                                   <L 7>
    var_10 = wp::extract(var_c, var_9);
    var_12 = wp::mul(var_11, var_section);
    var_13 = wp::add(var_12, var_e);
    var_14 = wp::address(var_values, var_13);
    var_17 = wp::load(var_14, var_values, var_16);
    var_15 = wp::mul(var_10, var_17);
    // v = 4 * section + e                                                                    <L 8>
    var_19 = wp::mul(var_18, var_section);
    var_20 = wp::add(var_19, var_e);
    // n = int(2)                                                                             <L 9>
    var_22 = wp::int(var_21);
    // while n + 1 <= m:                                                                      <L 10>
    start_while_1:;
    var_24 = wp::add(var_22, var_23);
    var_25 = (var_24 <= var_m);
    if ((var_25) == false) goto end_while_1;
        // even += c[n] * values[v]                                                           <L 11>
        var_26 = wp::extract(var_c, var_22);
        var_27 = wp::address(var_values, var_20);
        var_30 = wp::load(var_27, var_values, var_29);
        var_28 = wp::mul(var_26, var_30);
        var_31 = wp::add(var_4, var_28);
        // odd += c[n + 1] * values[v + section]                                              <L 12>
        var_33 = wp::add(var_22, var_32);
        var_34 = wp::extract(var_c, var_33);
        var_35 = wp::add(var_20, var_section);
        var_36 = wp::address(var_values, var_35);
        var_39 = wp::load(var_36, var_values, var_38);
        var_37 = wp::mul(var_34, var_39);
        var_40 = wp::add(var_15, var_37);
        // v += 2 * section                                                                   <L 13>
        var_42 = wp::mul(var_41, var_section);
        var_43 = wp::add(var_20, var_42);
        // n += 2                                                                             <L 14>
        var_45 = wp::add(var_22, var_44);
        wp::assign(var_4, var_31);
        wp::assign(var_15, var_40);
        wp::assign(var_20, var_43);
        wp::assign(var_22, var_45);
    goto start_while_1;
    end_while_1:;
    // if n <= m:                                                                             <L 15>
    var_46 = (var_22 <= var_m);
    if (var_46) {
        // even += c[n] * values[v]                                                           <L 16>
        var_47 = wp::extract(var_c, var_22);
        var_48 = wp::address(var_values, var_20);
        var_51 = wp::load(var_48, var_values, var_50);
        var_49 = wp::mul(var_47, var_51);
        var_52 = wp::add(var_4, var_49);
    }
    var_53 = wp::where(var_46, var_52, var_4);
    // return even + odd                                                                      <L 17>
    var_54 = wp::add(var_53, var_15);
    return var_54;
}


// /work/main/warpcrack/window/chebyshev.py:684
static wp::float32 held_row_value_0(
    wp::float32 var_u,
    wp::int32 var_j,
    wp::int32 var_rows,
    wp::float32 var_top)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::float32 var_2 = 0.0;
    wp::float32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    bool var_6;
    //---------
    // forward
    // def held_row_value(u: wp.float32, j: int, rows: int, top: wp.float32) -> wp.float32:       <L 685>
    // if j == 0:                                                                             <L 687>
    var_1 = (var_j == var_0);
    if (var_1) {
        // return wp.float32(0.0)                                                             <L 688>
        var_3 = wp::float32(var_2);
        return var_3;
    }
    // if j == rows - 1:                                                                      <L 689>
    var_5 = wp::sub(var_rows, var_4);
    var_6 = (var_j == var_5);
    if (var_6) {
        // return top                                                                         <L 690>
        return var_top;
    }
    // return u                                                                               <L 691>
    return var_u;
}


// /work/main/warpcrack/window/chebyshev.py:703
static bool out_of_bounds_0(
    wp::float32 var_u,
    wp::float32 var_displacement_bound)
{
    //---------
    // primal vars
    bool var_0;
    bool var_1;
    bool var_2;
    wp::float32 var_3;
    bool var_4;
    //---------
    // forward
    // def out_of_bounds(u: wp.float32, displacement_bound: wp.float32) -> bool:              <L 704>
    // return not wp.isfinite(u) or wp.abs(u) > displacement_bound                            <L 705>
    var_1 = wp::isfinite(var_u);
    var_2 = wp::unot(var_1);
    var_0 = var_2;
    if (!var_0) {
        var_3 = wp::abs(var_u);
        var_4 = (var_3 > var_displacement_bound);
        var_0 = var_0 || var_4;
    }
    return var_0;
}


// /work/main/warpcrack/window/chebyshev.py:708
static wp::float32 combine_series_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::float64> var_series,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_trial,
    wp::int32 var_m,
    wp::float32 var_top,
    wp::float32 var_displacement_bound)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::vec_t<25, wp::float32> var_1;
    wp::int32 var_2;
    const wp::float32 var_3 = 0.0;
    wp::float32 var_4;
    wp::int32* var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::int32* var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    wp::int32 var_13;
    wp::int32* var_14;
    wp::range_t var_15;
    wp::int32 var_16;
    wp::int32 var_17;
    wp::int32 var_18;
    wp::int32* var_19;
    wp::int32* var_20;
    wp::int32* var_21;
    wp::range_t var_22;
    wp::int32 var_23;
    wp::int32 var_24;
    wp::int32 var_25;
    wp::int32 var_26;
    wp::int32* var_27;
    wp::int32 var_28;
    wp::int32 var_29;
    wp::int32 var_30;
    wp::float32 var_31;
    wp::int32* var_32;
    wp::float32 var_33;
    wp::int32 var_34;
    bool var_35;
    const wp::float32 var_36 = 1.0;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::int32 var_39;
    //---------
    // forward
    // def combine_series(scratch: wp.array(dtype=wp.float32), series: wp.array3d(dtype=wp.float64), w: Window,       <L 709>
    // c = break_coefficients(series, w.r, m)                                                 <L 714>
    var_0 = &((var_w).r);
    var_2 = wp::load(var_0);
    var_1 = break_coefficients_0(var_series, var_2, var_m);
    // unstable = wp.float32(0.0)                                                             <L 715>
    var_4 = wp::float32(var_3);
    // for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):                 <L 716>
    var_5 = &((var_w).first);
    var_6 = &((var_lanes).lane_col);
    var_8 = wp::load(var_5);
    var_9 = wp::load(var_6);
    var_7 = wp::add(var_8, var_9);
    var_10 = &((var_w).last);
    var_13 = wp::load(var_10);
    var_12 = wp::add(var_13, var_11);
    var_14 = &((var_lanes).col_lanes);
    var_16 = wp::load(var_14);
    var_15 = wp::range(var_7, var_12, var_16);
    start_for_0:;
        if (iter_cmp(var_15) == 0) goto end_for_0;
        var_17 = wp::iter_next(var_15);
        // cb = column_start(w, i)                                                            <L 717>
        var_18 = column_start_0(var_w, var_17);
        // for j in range(lanes.lane_row, w.rows, lanes.row_lanes):                           <L 718>
        var_19 = &((var_lanes).lane_row);
        var_20 = &((var_w).rows);
        var_21 = &((var_lanes).row_lanes);
        var_23 = wp::load(var_19);
        var_24 = wp::load(var_20);
        var_25 = wp::load(var_21);
        var_22 = wp::range(var_23, var_24, var_25);
        start_for_2:;
            if (iter_cmp(var_22) == 0) goto end_for_2;
            var_26 = wp::iter_next(var_22);
            // e = cb + j * w.sj                                                              <L 719>
            var_27 = &((var_w).sj);
            var_29 = wp::load(var_27);
            var_28 = wp::mul(var_26, var_29);
            var_30 = wp::add(var_18, var_28);
            // u = held_row_value(combined_value(scratch, c, base, section, e, m), j, w.rows, top)       <L 720>
            var_31 = combined_value_0(var_scratch, var_1, var_base, var_section, var_30, var_m);
            var_32 = &((var_w).rows);
            var_34 = wp::load(var_32);
            var_33 = held_row_value_0(var_31, var_26, var_34, var_top);
            // if out_of_bounds(u, displacement_bound):                                       <L 721>
            var_35 = out_of_bounds_0(var_33, var_displacement_bound);
            if (var_35) {
                // unstable = wp.float32(1.0)                                                 <L 722>
                var_37 = wp::float32(var_36);
            }
            var_38 = wp::where(var_35, var_37, var_4);
            // scratch[trial + e] = u                                                         <L 723>
            var_39 = wp::add(var_trial, var_30);
            wp::array_store(var_scratch, var_39, var_33);
            wp::assign(var_4, var_38);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
    // return unstable                                                                        <L 724>
    return var_4;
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


// /work/main/warpcrack/window/chebyshev.py:283
static void adj_set_weights_0(
    wp::array_t<wp::vec_t<4, wp::float32>> var_weights,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::float32 var_scale,
    wp::array_t<wp::vec_t<4, wp::float32>> & adj_weights,
    wp::array_t<wp::uint8> & adj_window_bonds,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::float32 & adj_scale)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:845
static void adj__chebyshev_kernel__locals__update_weights_8(
    wp::array_t<wp::vec_t<4, wp::float32>> var_weights,
    wp::array_t<wp::float32> var_column_weights,
    wp::array_t<wp::uint8> var_window_bonds,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_span,
    wp::float32 var_scale,
    wp::array_t<wp::vec_t<4, wp::float32>> & adj_weights,
    wp::array_t<wp::float32> & adj_column_weights,
    wp::array_t<wp::uint8> & adj_window_bonds,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::int32 & adj_span,
    wp::float32 & adj_scale)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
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


// /work/main/warpcrack/window/chebyshev.py:176
static void adj__series_start_0(
    wp::float64 var_x,
    wp::int32 var_m,
    wp::float64 & adj_x,
    wp::int32 & adj_m,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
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
	// reverse mode disabled (no backward-enabled kernel depends on this function)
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


// /work/main/warpcrack/window/chebyshev.py:275
static void adj_vector_section_0(
    wp::int32 var_n,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 & adj_n,
    wp::int32 & adj_base,
    wp::int32 & adj_section,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:322
static void adj_recurrence_update_0(
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_e,
    wp::int32 var_n,
    wp::int32 var_m,
    wp::float32 var_u_here,
    wp::float32 var_q,
    wp::int32 var_prev,
    wp::int32 var_dst,
    wp::int32 var_bound,
    wp::float32 var_bound_scale,
    wp::array_t<wp::float32> & adj_scratch,
    wp::int32 & adj_e,
    wp::int32 & adj_n,
    wp::int32 & adj_m,
    wp::float32 & adj_u_here,
    wp::float32 & adj_q,
    wp::int32 & adj_prev,
    wp::int32 & adj_dst,
    wp::int32 & adj_bound,
    wp::float32 & adj_bound_scale)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:336
static void adj_held_rows_update_0(
    wp::array_t<wp::float32> var_scratch,
    wp::int32 var_cb,
    wp::int32 var_rows,
    wp::int32 var_sj,
    wp::int32 var_n,
    wp::int32 var_m,
    wp::int32 var_prev,
    wp::int32 var_src,
    wp::int32 var_dst,
    wp::int32 var_bound,
    wp::float32 var_bound_scale,
    wp::float32 var_top_step,
    wp::array_t<wp::float32> & adj_scratch,
    wp::int32 & adj_cb,
    wp::int32 & adj_rows,
    wp::int32 & adj_sj,
    wp::int32 & adj_n,
    wp::int32 & adj_m,
    wp::int32 & adj_prev,
    wp::int32 & adj_src,
    wp::int32 & adj_dst,
    wp::int32 & adj_bound,
    wp::float32 & adj_bound_scale,
    wp::float32 & adj_top_step)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:310
static void adj_scaled_rate_0(
    wp::array_t<wp::float32> var_scratch,
    wp::vec_t<4, wp::float32> var_w,
    wp::int32 var_src,
    wp::int32 var_e,
    wp::int32 var_sk,
    wp::float32 var_u_here,
    wp::float32 var_u_above,
    wp::float32 var_u_below,
    bool var_has_left,
    bool var_has_right,
    wp::array_t<wp::float32> & adj_scratch,
    wp::vec_t<4, wp::float32> & adj_w,
    wp::int32 & adj_src,
    wp::int32 & adj_e,
    wp::int32 & adj_sk,
    wp::float32 & adj_u_here,
    wp::float32 & adj_u_above,
    wp::float32 & adj_u_below,
    bool & adj_has_left,
    bool & adj_has_right,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:345
static void adj_bead_chebyshev_pass_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::vec_t<4, wp::float32>> var_weights,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_n,
    wp::int32 var_m,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_bound,
    wp::float32 var_bound_scale,
    wp::float32 var_top_step,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::vec_t<4, wp::float32>> & adj_weights,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::int32 & adj_n,
    wp::int32 & adj_m,
    wp::int32 & adj_base,
    wp::int32 & adj_section,
    wp::int32 & adj_bound,
    wp::float32 & adj_bound_scale,
    wp::float32 & adj_top_step)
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


// /work/main/warpcrack/window/chebyshev.py:439
static void adj_interpolated_peak_0(
    wp::float64 var_y0,
    wp::float64 var_d0,
    wp::float64 var_y1,
    wp::float64 var_d1,
    wp::float64 var_width,
    bool var_two_sided,
    wp::float64 & adj_y0,
    wp::float64 & adj_d0,
    wp::float64 & adj_y1,
    wp::float64 & adj_d1,
    wp::float64 & adj_width,
    bool & adj_two_sided,
    wp::float64 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:470
static void adj_sample_coefficients_0(
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    wp::int32 var_r,
    wp::int32 var_j,
    wp::int32 var_m,
    wp::array_t<wp::vec_t<8, wp::float64>> & adj_samples,
    wp::int32 & adj_r,
    wp::int32 & adj_j,
    wp::int32 & adj_m,
    wp::vec_t<25, wp::float64> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:385
static void adj_series_at_0(
    wp::float64 var_x,
    wp::int32 var_m,
    wp::float64 & adj_x,
    wp::int32 & adj_m,
    wp::vec_t<25, wp::float64> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:410
static void adj_series_strain_0(
    wp::vec_t<25, wp::float64> var_c,
    wp::vec_t<25, wp::float64> var_strain_terms,
    wp::int32 var_m,
    bool var_two_sided,
    wp::vec_t<25, wp::float64> & adj_c,
    wp::vec_t<25, wp::float64> & adj_strain_terms,
    wp::int32 & adj_m,
    bool & adj_two_sided,
    wp::float64 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:421
static void adj_variation_bound_0(
    wp::vec_t<25, wp::float64> var_ca,
    wp::vec_t<25, wp::float64> var_cb,
    wp::float64 var_xa,
    wp::float64 var_xb,
    wp::vec_t<25, wp::float64> var_strain_terms,
    wp::int32 var_m,
    wp::float64 var_tolerance,
    wp::vec_t<25, wp::float64> & adj_ca,
    wp::vec_t<25, wp::float64> & adj_cb,
    wp::float64 & adj_xa,
    wp::float64 & adj_xb,
    wp::vec_t<25, wp::float64> & adj_strain_terms,
    wp::int32 & adj_m,
    wp::float64 & adj_tolerance,
    wp::float64 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:482
static void adj_first_crossing_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    wp::int32 var_r,
    wp::int32 var_a,
    wp::int32 var_b,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_m,
    wp::float64 var_z,
    bool var_two_sided,
    wp::float64 var_s0,
    wp::float64 var_critical,
    wp::float64 var_threshold,
    wp::float64 var_inv_spacing,
    wp::float64 var_resolution,
    wp::float64 var_tolerance,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::vec_t<8, wp::float64>> & adj_samples,
    wp::int32 & adj_r,
    wp::int32 & adj_a,
    wp::int32 & adj_b,
    wp::int32 & adj_base,
    wp::int32 & adj_section,
    wp::int32 & adj_m,
    wp::float64 & adj_z,
    bool & adj_two_sided,
    wp::float64 & adj_s0,
    wp::float64 & adj_critical,
    wp::float64 & adj_threshold,
    wp::float64 & adj_inv_spacing,
    wp::float64 & adj_resolution,
    wp::float64 & adj_tolerance,
    wp::vec_t<2, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:601
static void adj_chebyshev_crossings_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::uint8> var_window_bonds,
    wp::array_t<wp::vec_t<8, wp::float64>> var_samples,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_bound,
    wp::int32 var_m,
    wp::float64 var_z,
    DeviceBreakRule_568f7c6a var_rule,
    wp::float32 var_slack,
    wp::float64 var_series_tolerance,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::uint8> & adj_window_bonds,
    wp::array_t<wp::vec_t<8, wp::float64>> & adj_samples,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::int32 & adj_base,
    wp::int32 & adj_section,
    wp::int32 & adj_bound,
    wp::int32 & adj_m,
    wp::float64 & adj_z,
    DeviceBreakRule_568f7c6a & adj_rule,
    wp::float32 & adj_slack,
    wp::float64 & adj_series_tolerance,
    wp::vec_t<2, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:694
static void adj_break_coefficients_0(
    wp::array_t<wp::float64> var_series,
    wp::int32 var_r,
    wp::int32 var_m,
    wp::array_t<wp::float64> & adj_series,
    wp::int32 & adj_r,
    wp::int32 & adj_m,
    wp::vec_t<25, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:0
static void adj_combined_value_0(
    wp::array_t<wp::float32> var_values,
    wp::vec_t<25, wp::float32> var_c,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_e,
    wp::int32 var_m,
    wp::array_t<wp::float32> & adj_values,
    wp::vec_t<25, wp::float32> & adj_c,
    wp::int32 & adj_base,
    wp::int32 & adj_section,
    wp::int32 & adj_e,
    wp::int32 & adj_m,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:684
static void adj_held_row_value_0(
    wp::float32 var_u,
    wp::int32 var_j,
    wp::int32 var_rows,
    wp::float32 var_top,
    wp::float32 & adj_u,
    wp::int32 & adj_j,
    wp::int32 & adj_rows,
    wp::float32 & adj_top,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:703
static void adj_out_of_bounds_0(
    wp::float32 var_u,
    wp::float32 var_displacement_bound,
    wp::float32 & adj_u,
    wp::float32 & adj_displacement_bound,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/warpcrack/window/chebyshev.py:708
static void adj_combine_series_0(
    wp::array_t<wp::float32> var_scratch,
    wp::array_t<wp::float64> var_series,
    Window_c46d9f72 var_w,
    Lanes_d80eab3a var_lanes,
    wp::int32 var_base,
    wp::int32 var_section,
    wp::int32 var_trial,
    wp::int32 var_m,
    wp::float32 var_top,
    wp::float32 var_displacement_bound,
    wp::array_t<wp::float32> & adj_scratch,
    wp::array_t<wp::float64> & adj_series,
    Window_c46d9f72 & adj_w,
    Lanes_d80eab3a & adj_lanes,
    wp::int32 & adj_base,
    wp::int32 & adj_section,
    wp::int32 & adj_trial,
    wp::int32 & adj_m,
    wp::float32 & adj_top,
    wp::float32 & adj_displacement_bound,
    wp::float32 & adj_ret)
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

struct wp_args__chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb {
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
    wp::array_t<wp::vec_t<4, wp::float32>> weights;
    wp::array_t<wp::float32> columns;
    wp::array_t<wp::float32> column_weights;
    SeriesTables_06fef5af tables;
    Layout_fc006dd6 layout;
    wp::int32 iterations;
    wp::float32 relax_rate;
    wp::float64 min_step;
    DeviceBreakRule_568f7c6a rule;
    EventLog_815d7147 events;
};


template <bool wp_linear_contiguous>
static void _chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb *_wp_args)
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
    wp::array_t<wp::vec_t<4, wp::float32>> var_weights = _wp_args->weights;
    wp::array_t<wp::float32> var_columns = _wp_args->columns;
    wp::array_t<wp::float32> var_column_weights = _wp_args->column_weights;
    SeriesTables_06fef5af var_tables = _wp_args->tables;
    Layout_fc006dd6 var_layout = _wp_args->layout;
    wp::int32 var_iterations = _wp_args->iterations;
    wp::float32 var_relax_rate = _wp_args->relax_rate;
    wp::float64 var_min_step = _wp_args->min_step;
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
    wp::array_t<wp::float64>* var_26;
    wp::array_t<wp::float64> var_27;
    wp::array_t<wp::float64> var_28;
    wp::array_t<wp::vec_t<8, wp::float64>>* var_29;
    wp::array_t<wp::vec_t<8, wp::float64>> var_30;
    wp::array_t<wp::vec_t<8, wp::float64>> var_31;
    wp::float64* var_32;
    wp::float64 var_33;
    wp::float64 var_34;
    wp::float64* var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::int32* var_38;
    wp::int32 var_39;
    wp::int32 var_40;
    const wp::int32 var_41 = 2;
    wp::int32 var_42;
    wp::float64 var_43;
    wp::float64 var_44;
    wp::float32 var_45;
    wp::float64 var_46;
    wp::float64 var_47;
    wp::float32 var_48;
    wp::float32 var_49;
    wp::float64* var_50;
    wp::float32 var_51;
    const wp::int32 var_52 = 1;
    wp::float64 var_53;
    wp::float32 var_54;
    wp::int32* var_55;
    wp::int32 var_56;
    const wp::int32 var_57 = 1;
    wp::int32 var_58;
    wp::int32* var_59;
    const wp::int32 var_60 = 0;
    bool var_61;
    const wp::int32 var_62 = 1;
    wp::int32 var_63;
    bool var_64;
    wp::float64* var_65;
    wp::float64 var_66;
    const wp::int32 var_67 = 1;
    wp::float64 var_68;
    wp::float64* var_69;
    wp::float64 var_70;
    const wp::int32 var_71 = 1;
    wp::float64 var_72;
    const wp::int32 var_73 = 0;
    wp::float64* var_74;
    wp::float64 var_75;
    const wp::int32 var_76 = 2;
    wp::float64 var_77;
    const wp::int32 var_78 = 1;
    wp::float64* var_79;
    wp::float64 var_80;
    const wp::int32 var_81 = 2;
    wp::float64 var_82;
    const wp::int32 var_83 = 0;
    bool var_84;
    const wp::int32 var_85 = 0;
    const wp::int32 var_86 = 0;
    wp::int32 var_87;
    const wp::int32 var_88 = 1;
    wp::int32 var_89;
    Window_c46d9f72 var_90;
    wp::range_t var_91;
    wp::int32 var_92;
    const wp::int32 var_93 = 2;
    wp::int32 var_94;
    Window_c46d9f72 var_95;
    wp::int32 var_96;
    bool var_97;
    const wp::int32 var_98 = 1;
    bool var_99;
    const wp::int32 var_100 = 0;
    wp::int32 var_101;
    const wp::int32 var_102 = 1;
    wp::int32 var_103;
    wp::int32 var_104;
    wp::float64* var_105;
    wp::float64 var_106;
    wp::float64 var_107;
    wp::float64* var_108;
    wp::float64 var_109;
    const wp::int32 var_110 = 1;
    wp::float64 var_111;
    wp::float64* var_112;
    wp::float64 var_113;
    const wp::int32 var_114 = 1;
    wp::float64 var_115;
    wp::array_t<wp::float64>* var_116;
    wp::array_t<wp::float64> var_117;
    wp::float64* var_118;
    wp::float64 var_119;
    const wp::int32 var_120 = 1;
    wp::float64 var_121;
    wp::float64 var_122;
    wp::float64 var_123;
    wp::float64 var_124;
    const wp::int32 var_125 = 0;
    bool var_126;
    wp::array_t<wp::int32>* var_127;
    wp::int32* var_128;
    wp::int32 var_129;
    wp::array_t<wp::int32> var_130;
    wp::int32 var_131;
    wp::array_t<wp::int32>* var_132;
    wp::array_t<wp::int32> var_133;
    wp::int32* var_134;
    wp::int32 var_135;
    const wp::int32 var_136 = 1;
    wp::int32 var_137;
    const wp::int32 var_138 = 0;
    bool var_139;
    wp::array_t<wp::float64>* var_140;
    wp::array_t<wp::float64> var_141;
    wp::float64* var_142;
    const wp::int32 var_143 = 1;
    wp::int32 var_144;
    wp::float32 var_145;
    wp::float64 var_146;
    wp::float64 var_147;
    const wp::int32 var_148 = 1;
    wp::float64 var_149;
    wp::array_t<wp::float64>* var_150;
    wp::array_t<wp::float64> var_151;
    wp::float64* var_152;
    wp::float64* var_153;
    wp::float64 var_154;
    wp::float32 var_155;
    const wp::int32 var_156 = 1;
    wp::float64 var_157;
    const wp::int32 var_158 = 1;
    wp::float64 var_159;
    wp::float32 var_160;
    wp::float64 var_161;
    wp::float64 var_162;
    wp::float64 var_163;
    wp::float64 var_164;
    wp::float32 var_165;
    wp::float32* var_166;
    wp::float32 var_167;
    wp::float32 var_168;
    const wp::int32 var_169 = 1;
    wp::int32 var_170;
    wp::range_t var_171;
    wp::int32 var_172;
    const wp::int32 var_173 = 8;
    wp::float64* var_174;
    wp::float32 var_175;
    const wp::int32 var_176 = 3;
    wp::float64 var_177;
    wp::float32 var_178;
    const bool var_179 = false;
    bool var_180;
    const wp::int32 var_181 = 0;
    bool var_182;
    const wp::int32 var_183 = 0;
    bool var_184;
    const wp::int32 var_185 = 1;
    wp::int32 var_186;
    wp::vec_t<2, wp::float32> var_187;
    const wp::int32 var_188 = 0;
    wp::float32 var_189;
    const wp::float32 var_190 = 2.0;
    wp::float32 var_191;
    bool var_192;
    const wp::int32 var_193 = 0;
    const wp::int32 var_194 = 0;
    wp::float32 var_195;
    wp::float32 var_196;
    const wp::int32 var_197 = 1;
    wp::float32 var_198;
    const wp::float32 var_199 = 0.0;
    wp::float32 var_200;
    bool var_201;
    const wp::int32 var_202 = 1;
    const wp::int32 var_203 = 1;
    wp::float32 var_204;
    wp::float32 var_205;
    wp::float64 var_206;
    wp::float32* var_207;
    wp::float32 var_208;
    const wp::int32 var_209 = 3;
    wp::float32 var_210;
    wp::float32* var_211;
    const wp::float32 var_212 = 0.0;
    wp::float32 var_213;
    bool var_214;
    const wp::int32 var_215 = 3;
    wp::float32 var_216;
    const wp::float32 var_217 = 1.0;
    wp::float32 var_218;
    bool var_219;
    wp::float64 var_220;
    const bool var_221 = true;
    wp::float64 var_222;
    bool var_223;
    const wp::int32 var_224 = 0;
    bool var_225;
    const wp::int32 var_226 = 9;
    wp::float64 var_227;
    const bool var_228 = true;
    wp::float64 var_229;
    wp::float64 var_230;
    wp::float64* var_231;
    wp::float64* var_232;
    wp::float32 var_233;
    const wp::int32 var_234 = 1;
    wp::float64 var_235;
    const wp::int32 var_236 = 1;
    wp::float64 var_237;
    wp::float32 var_238;
    const bool var_239 = false;
    wp::float32* var_240;
    wp::float32 var_241;
    wp::float32 var_242;
    const wp::float32 var_243 = 0.0;
    wp::float32 var_244;
    bool var_245;
    const wp::int32 var_246 = 2;
    const wp::float32 var_247 = 1.0;
    wp::float32 var_248;
    wp::float32 var_249;
    wp::float32* var_250;
    const wp::float32 var_251 = 0.0;
    wp::float32 var_252;
    bool var_253;
    const wp::int32 var_254 = 3;
    wp::float32 var_255;
    const wp::int32 var_256 = 0;
    bool var_257;
    const wp::int32 var_258 = 1;
    const wp::int32 var_259 = 0;
    const wp::int32 var_260 = 1;
    wp::int32 var_261;
    wp::int32 var_262;
    wp::float64 var_263;
    bool var_264;
    wp::int32 var_265;
    bool var_266;
    bool var_267;
    const bool var_268 = false;
    bool var_269;
    wp::int32* var_270;
    wp::float64* var_271;
    wp::float64* var_272;
    wp::float64* var_273;
    wp::int32 var_274;
    wp::int32 var_275;
    const wp::int32 var_276 = 1;
    wp::float64 var_277;
    const wp::int32 var_278 = 1;
    wp::float64 var_279;
    const wp::int32 var_280 = 1;
    wp::float64 var_281;
    bool var_282;
    wp::int32 var_283;
    bool var_284;
    wp::float64 var_285;
    bool var_286;
    wp::float64 var_287;
    wp::float64 var_288;
    wp::float64 var_289;
    wp::int32 var_290;
    const wp::int32 var_291 = 1;
    wp::int32 var_292;
    wp::float64 var_293;
    wp::float64 var_294;
    wp::int32 var_295;
    wp::float64* var_296;
    wp::float64 var_297;
    wp::float64 var_298;
    wp::float64 var_299;
    bool var_300;
    const wp::float32 var_301 = 1.05;
    wp::float64 var_302;
    wp::float64 var_303;
    wp::float64 var_304;
    wp::float64 var_305;
    const wp::float32 var_306 = 0.25;
    wp::float64 var_307;
    wp::float64 var_308;
    wp::float64 var_309;
    wp::float64* var_310;
    wp::float64 var_311;
    wp::float64 var_312;
    wp::float64 var_313;
    const wp::int32 var_314 = 0;
    bool var_315;
    const wp::int32 var_316 = 0;
    const wp::int32 var_317 = 1;
    wp::int32 var_318;
    //---------
    // forward
    // def multi_window_chebyshev(                                                            <L 855>
    // r, lane = wp.tid()                                                                     <L 894>
    builtin_tid2d(var_0, var_1);
    // lanes = lanes_of(lane, wp.block_dim(), layout.row_lanes)                               <L 895>
    var_2 = builtin_block_dim();
    var_3 = &((var_layout).row_lanes);
    var_5 = wp::load(var_3);
    var_4 = lanes_of_0(var_1, var_2, var_5);
    // scratch = buffers.scratch                                                              <L 896>
    var_6 = &((var_buffers).scratch);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // window_bonds = buffers.window_bonds                                                    <L 897>
    var_9 = &((var_buffers).window_bonds);
    var_11 = wp::load(var_9);
    var_10 = wp::copy(var_11);
    // votes = buffers.votes                                                                  <L 898>
    var_12 = &((var_buffers).votes);
    var_14 = wp::load(var_12);
    var_13 = wp::copy(var_14);
    // rows = state.shape[2]                                                                  <L 899>
    var_15 = &(var_state.shape);
    var_18 = wp::load(var_15);
    var_17 = wp::extract(var_18, var_16);
    // cols = state.shape[3]                                                                  <L 900>
    var_19 = &(var_state.shape);
    var_22 = wp::load(var_19);
    var_21 = wp::extract(var_22, var_20);
    // section = layout.section                                                               <L 901>
    var_23 = &((var_layout).section);
    var_25 = wp::load(var_23);
    var_24 = wp::copy(var_25);
    // series = tables.series                                                                 <L 902>
    var_26 = &((var_tables).series);
    var_28 = wp::load(var_26);
    var_27 = wp::copy(var_28);
    // samples = tables.samples                                                               <L 903>
    var_29 = &((var_tables).samples);
    var_31 = wp::load(var_29);
    var_30 = wp::copy(var_31);
    // spectral_radius = tables.spectral_radius                                               <L 904>
    var_32 = &((var_tables).spectral_radius);
    var_34 = wp::load(var_32);
    var_33 = wp::copy(var_34);
    // series_tolerance = tables.tolerance                                                    <L 905>
    var_35 = &((var_tables).tolerance);
    var_37 = wp::load(var_35);
    var_36 = wp::copy(var_37);
    // span = layout.sr / rows  # columns of a replica's window section (one lane: a column is contiguous)       <L 906>
    var_38 = &((var_layout).sr);
    var_40 = wp::load(var_38);
    var_39 = wp::div(var_40, var_17);
    // bound = 2 * section                                                                    <L 907>
    var_42 = wp::mul(var_41, var_24);
    // two_over_lambda = wp.float32(wp.float64(2.0) / spectral_radius)                        <L 908>
    var_43 = 2.0;
    var_44 = wp::div(var_43, var_33);
    var_45 = wp::float32(var_44);
    // half_lambda = wp.float32(wp.float64(0.5) * spectral_radius)                            <L 909>
    var_46 = 0.5;
    var_47 = wp::mul(var_46, var_33);
    var_48 = wp::float32(var_47);
    // spring_weight = relax_rate * two_over_lambda  # (2 / lambda) E / eta, of an intact spring       <L 910>
    var_49 = wp::mul(var_relax_rate, var_45);
    // top_step = two_over_lambda * wp.float32(top_speed[r])                                  <L 911>
    var_50 = wp::address(var_top_speed, var_0);
    var_53 = wp::load(var_50, var_top_speed, var_52);
    var_51 = wp::float32(var_53);
    var_54 = wp::mul(var_45, var_51);
    // tip = window_tip[r]                                                                    <L 912>
    var_55 = wp::address(var_window_tip, var_0);
    var_58 = wp::load(var_55, var_window_tip, var_57);
    var_56 = wp::copy(var_58);
    // running = active[r] != 0                                                               <L 913>
    var_59 = wp::address(var_active, var_0);
    var_63 = wp::load(var_59, var_active, var_62);
    var_61 = (var_63 != var_60);
    // entered = running  # a replica that stops in this launch finishes here (its parked flaps)       <L 914>
    var_64 = wp::copy(var_61);
    // t = time[r]                                                                            <L 915>
    var_65 = wp::address(var_time, var_0);
    var_68 = wp::load(var_65, var_time, var_67);
    var_66 = wp::copy(var_68);
    // planned = step[r]  # every lane keeps the replica's scalars, updated alike; lane 0 writes them back       <L 916>
    var_69 = wp::address(var_step, var_0);
    var_72 = wp::load(var_69, var_step, var_71);
    var_70 = wp::copy(var_72);
    // last_advance = advance[r, 0]                                                           <L 917>
    var_74 = wp::address(var_advance, var_0, var_73);
    var_77 = wp::load(var_74, var_advance, var_76);
    var_75 = wp::copy(var_77);
    // interval = advance[r, 1]                                                               <L 918>
    var_79 = wp::address(var_advance, var_0, var_78);
    var_82 = wp::load(var_79, var_advance, var_81);
    var_80 = wp::copy(var_82);
    // if lane == 0:                                                                          <L 919>
    var_84 = (var_1 == var_83);
    if (var_84) {
        // clear_votes(votes, 0, r)                                                           <L 920>
        clear_votes_0(var_13, var_85, var_0);
    }
    // held = int(0)                                                                          <L 921>
    var_87 = wp::int(var_86);
    // loaded = int(1)                                                                        <L 922>
    var_89 = wp::int(var_88);
    // w = window_at(layout, r, tip, rows, cols)  # the window of the current iteration       <L 923>
    var_90 = window_at_0(var_layout, var_0, var_56, var_17, var_21);
    // for it in range(iterations):                                                           <L 924>
    var_91 = wp::range(var_iterations);
    start_for_0:;
        if (iter_cmp(var_91) == 0) goto end_for_0;
        var_92 = wp::iter_next(var_91);
        // slot = it % 2                                                                      <L 925>
        var_94 = wp::mod(var_92, var_93);
        // w = window_at(layout, r, tip, rows, cols)                                          <L 926>
        var_95 = window_at_0(var_layout, var_0, var_56, var_17, var_21);
        // base = held * section                                                              <L 927>
        var_96 = wp::mul(var_87, var_24);
        // if not running:                                                                    <L 928>
        var_97 = wp::unot(var_61);
        if (var_97) {
            // leave_launch(state, bonds, scratch, wake, stop_reason, base, w, lanes, entered, running, loaded, t,       <L 929>
            // min_step, events)                                                              <L 930>
            leave_launch_0(var_state, var_bonds, var_7, var_wake, var_stop_reason, var_96, var_95, var_4, var_64, var_61, var_89, var_66, var_min_step, var_events);
            // return                                                                         <L 931>
            return;
        }
        // if loaded == 1:                                                                    <L 932>
        var_99 = (var_89 == var_98);
        if (var_99) {
            // load_window(state, bonds, scratch, window_bonds, base, w, lanes)               <L 933>
            load_window_0(var_state, var_bonds, var_7, var_10, var_96, var_95, var_4);
            // block_barrier()  # the weights read the neighbours' bonds                      <L 934>
            block_barrier_0();
            // update_weights(weights, column_weights, window_bonds, w, lanes, span, spring_weight)       <L 935>
            _chebyshev_kernel__locals__update_weights_8(var_weights, var_column_weights, var_10, var_95, var_4, var_39, var_49);
            // loaded = 0                                                                     <L 936>
        }
        var_101 = wp::where(var_99, var_100, var_89);
        // trial = (1 - held) * section                                                       <L 937>
        var_103 = wp::sub(var_102, var_87);
        var_104 = wp::mul(var_103, var_24);
        // h = clamp_step(wp.min(planned, tables.longest), t, landing_time[r], min_step)       <L 938>
        var_105 = &((var_tables).longest);
        var_107 = wp::load(var_105);
        var_106 = wp::min(var_70, var_107);
        var_108 = wp::address(var_landing_time, var_0);
        var_111 = wp::load(var_108, var_landing_time, var_110);
        var_109 = clamp_step_0(var_106, var_66, var_111, var_min_step);
        // h = clamp_step(h, t, stop_time[r], min_step)                                       <L 939>
        var_112 = wp::address(var_stop_time, var_0);
        var_115 = wp::load(var_112, var_stop_time, var_114);
        var_113 = clamp_step_0(var_109, var_66, var_115, var_min_step);
        // h = clamp_step(h, t, wake.failure[r], min_step)                                    <L 940>
        var_116 = &((var_wake).failure);
        var_117 = wp::load(var_116);
        var_118 = wp::address(var_117, var_0);
        var_121 = wp::load(var_118, var_117, var_120);
        var_119 = clamp_step_0(var_113, var_66, var_121, var_min_step);
        // z = wp.float64(0.5) * spectral_radius * h                                          <L 941>
        var_122 = 0.5;
        var_123 = wp::mul(var_122, var_33);
        var_124 = wp::mul(var_123, var_119);
        // if lane == 0:                                                                      <L 942>
        var_126 = (var_1 == var_125);
        if (var_126) {
            // fill_series(series, samples, tables.order, r, z, spectral_radius, tables.max_order, series_tolerance)       <L 943>
            var_127 = &((var_tables).order);
            var_128 = &((var_tables).max_order);
            var_130 = wp::load(var_127);
            var_131 = wp::load(var_128);
            var_129 = fill_series_0(var_27, var_30, var_130, var_0, var_124, var_33, var_131, var_36);
        }
        // block_barrier()  # the window is loaded and the tables are written                 <L 944>
        block_barrier_0();
        // m = tables.order[r]                                                                <L 945>
        var_132 = &((var_tables).order);
        var_133 = wp::load(var_132);
        var_134 = wp::address(var_133, var_0);
        var_137 = wp::load(var_134, var_133, var_136);
        var_135 = wp::copy(var_137);
        // if lane == 0:                                                                      <L 946>
        var_139 = (var_1 == var_138);
        if (var_139) {
            // tables.passes[r] = tables.passes[r] + wp.float64(float(m + 1))                 <L 947>
            var_140 = &((var_tables).passes);
            var_141 = wp::load(var_140);
            var_142 = wp::address(var_141, var_0);
            var_144 = wp::add(var_135, var_143);
            var_145 = wp::float(var_144);
            var_146 = wp::float64(var_145);
            var_149 = wp::load(var_142, var_141, var_148);
            var_147 = wp::add(var_149, var_146);
            var_150 = &((var_tables).passes);
            var_151 = wp::load(var_150);
            wp::array_store(var_151, var_0, var_147);
        }
        // travel = wp.float64(wp.abs(top_displacement(top_offset[r], top_speed[r], t + h)))       <L 949>
        var_152 = wp::address(var_top_offset, var_0);
        var_153 = wp::address(var_top_speed, var_0);
        var_154 = wp::add(var_66, var_119);
        var_157 = wp::load(var_152, var_top_offset, var_156);
        var_159 = wp::load(var_153, var_top_speed, var_158);
        var_155 = top_displacement_0(var_157, var_159, var_154);
        var_160 = wp::abs(var_155);
        var_161 = wp::float64(var_160);
        // slack = wp.float32(wp.float64(4.0) * series_tolerance * travel) * rule.inv_spacing       <L 950>
        var_162 = 4.0;
        var_163 = wp::mul(var_162, var_36);
        var_164 = wp::mul(var_163, var_161);
        var_165 = wp::float32(var_164);
        var_166 = &((var_rule).inv_spacing);
        var_168 = wp::load(var_166);
        var_167 = wp::mul(var_165, var_168);
        // for n in range(m + 1):                                                             <L 951>
        var_170 = wp::add(var_135, var_169);
        var_171 = wp::range(var_170);
        start_for_3:;
            if (iter_cmp(var_171) == 0) goto end_for_3;
            var_172 = wp::iter_next(var_171);
            // bound_scale = wp.float32(series[r, DHAT_ROW, n]) * half_lambda                 <L 952>
            var_174 = wp::address(var_27, var_0, var_173, var_172);
            var_177 = wp::load(var_174, var_27, var_176);
            var_175 = wp::float32(var_177);
            var_178 = wp::mul(var_175, var_48);
            // if wp.static(by_column):                                                       <L 953>
            // bead_chebyshev_pass(scratch, weights, w, lanes, n, m, base, section, bound, bound_scale, top_step)       <L 957>
            bead_chebyshev_pass_0(var_7, var_weights, var_95, var_4, var_172, var_135, var_96, var_24, var_42, var_178, var_54);
            // block_barrier()                                                                <L 958>
            block_barrier_0();
            // if n == 0 and lane == 0:  # the other slot's last reads were before this barrier       <L 959>
            var_182 = (var_172 == var_181);
            var_180 = var_182;
            if (var_180) {
                var_184 = (var_1 == var_183);
                var_180 = var_180 && var_184;
            }
            if (var_180) {
                // clear_votes(votes, 1 - slot, r)                                            <L 960>
                var_186 = wp::sub(var_185, var_94);
                clear_votes_0(var_13, var_186, var_0);
            }
            goto start_for_3;
        end_for_3:;
        // mine = chebyshev_crossings(scratch, window_bonds, samples, w, lanes, base, section, bound, m, z, rule,       <L 961>
        // slack, series_tolerance)                                                           <L 962>
        var_187 = chebyshev_crossings_0(var_7, var_10, var_30, var_95, var_4, var_96, var_24, var_42, var_135, var_124, var_rule, var_167, var_36);
        // if mine[0] < wp.float32(2.0):                                                      <L 963>
        var_189 = wp::extract(var_187, var_188);
        var_191 = wp::float32(var_190);
        var_192 = (var_189 < var_191);
        if (var_192) {
            // wp.atomic_min(votes, slot, r, VOTE_CROSSING, mine[0])                          <L 964>
            var_195 = wp::extract(var_187, var_194);
            var_196 = wp::atomic_min(var_13, var_94, var_0, var_193, var_195);
        }
        // if mine[1] > wp.float32(0.0):                                                      <L 965>
        var_198 = wp::extract(var_187, var_197);
        var_200 = wp::float32(var_199);
        var_201 = (var_198 > var_200);
        if (var_201) {
            // wp.atomic_max(votes, slot, r, VOTE_AT_CRITICAL, mine[1])                       <L 966>
            var_204 = wp::extract(var_187, var_203);
            var_205 = wp::atomic_max(var_13, var_94, var_0, var_202, var_204);
        }
        // block_barrier()                                                                    <L 967>
        block_barrier_0();
        // theta = wp.float64(1.0)                                                            <L 968>
        var_206 = 1.0;
        // crossing = votes[slot, r, VOTE_CROSSING]                                           <L 969>
        var_207 = wp::address(var_13, var_94, var_0, var_193);
        var_210 = wp::load(var_207, var_13, var_209);
        var_208 = wp::copy(var_210);
        // broke = votes[slot, r, VOTE_AT_CRITICAL] > wp.float32(0.0)                         <L 970>
        var_211 = wp::address(var_13, var_94, var_0, var_202);
        var_213 = wp::float32(var_212);
        var_216 = wp::load(var_211, var_13, var_215);
        var_214 = (var_216 > var_213);
        // if crossing <= wp.float32(1.0):                                                    <L 971>
        var_218 = wp::float32(var_217);
        var_219 = (var_208 <= var_218);
        if (var_219) {
            // theta = wp.float64(crossing)                                                   <L 972>
            var_220 = wp::float64(var_208);
            // broke = True                                                                   <L 973>
        }
        var_222 = wp::where(var_219, var_220, var_206);
        var_223 = wp::where(var_219, var_221, var_214);
        // if lane == 0:                                                                      <L 974>
        var_225 = (var_1 == var_224);
        if (var_225) {
            // store_series(series, r, BREAK_ROW, theta * z, m, True)                         <L 975>
            var_227 = wp::mul(var_222, var_124);
            store_series_0(var_27, var_0, var_226, var_227, var_135, var_228);
        }
        // block_barrier()                                                                    <L 976>
        block_barrier_0();
        // t_end = t + theta * h                                                              <L 977>
        var_229 = wp::mul(var_222, var_119);
        var_230 = wp::add(var_66, var_229);
        // top = wp.float32(top_displacement(top_offset[r], top_speed[r], t_end))             <L 978>
        var_231 = wp::address(var_top_offset, var_0);
        var_232 = wp::address(var_top_speed, var_0);
        var_235 = wp::load(var_231, var_top_offset, var_234);
        var_237 = wp::load(var_232, var_top_speed, var_236);
        var_233 = top_displacement_0(var_235, var_237, var_230);
        var_238 = wp::float32(var_233);
        // if wp.static(by_column):                                                           <L 979>
        // unstable = combine_series(scratch, series, w, lanes, base, section, trial, m, top,       <L 983>
        // rule.displacement_bound)                                                           <L 984>
        var_240 = &((var_rule).displacement_bound);
        var_242 = wp::load(var_240);
        var_241 = combine_series_0(var_7, var_27, var_95, var_4, var_96, var_24, var_104, var_135, var_238, var_242);
        // if unstable > wp.float32(0.0):                                                     <L 985>
        var_244 = wp::float32(var_243);
        var_245 = (var_241 > var_244);
        if (var_245) {
            // wp.atomic_max(votes, slot, r, VOTE_UNSTABLE, wp.float32(1.0))                  <L 986>
            var_248 = wp::float32(var_247);
            var_249 = wp::atomic_max(var_13, var_94, var_0, var_246, var_248);
        }
        // block_barrier()  # the step's end state is complete before the breaks read neighbours       <L 987>
        block_barrier_0();
        // if votes[slot, r, VOTE_UNSTABLE] > wp.float32(0.0):                                <L 988>
        var_250 = wp::address(var_13, var_94, var_0, var_246);
        var_252 = wp::float32(var_251);
        var_255 = wp::load(var_250, var_13, var_254);
        var_253 = (var_255 > var_252);
        if (var_253) {
            // if lane == 0:                                                                  <L 989>
            var_257 = (var_1 == var_256);
            if (var_257) {
                // blowup[r] = 1                                                              <L 990>
                wp::array_store(var_blowup, var_0, var_258);
                // active[r] = 0                                                              <L 991>
                wp::array_store(var_active, var_0, var_259);
            }
            // store_window(state, scratch, base, w, lanes)                                   <L 992>
            store_window_0(var_state, var_7, var_96, var_95, var_4);
            // return                                                                         <L 993>
            return;
        }
        // held = 1 - held                                                                    <L 995>
        var_261 = wp::sub(var_260, var_87);
        // base = trial                                                                       <L 996>
        var_262 = wp::copy(var_104);
        // t = t_end                                                                          <L 997>
        var_263 = wp::copy(var_230);
        // running = accept_time(time, stop_time, stop_reason, active, wake, r, lane, t, min_step)       <L 998>
        var_264 = accept_time_0(var_time, var_stop_time, var_stop_reason, var_active, var_wake, var_0, var_1, var_263, var_min_step);
        // new_tip = tip                                                                      <L 999>
        var_265 = wp::copy(var_56);
        // if broke:                                                                          <L 1000>
        var_266 = wp::copy(var_223);
        if (var_266) {
            // if break_and_vote(bonds, window_bonds, scratch, votes, slot, base, w, lanes, t, rule, tip, events,       <L 1001>
            // active, stop_reason):                                                          <L 1002>
            var_267 = break_and_vote_0(var_bonds, var_10, var_7, var_13, var_94, var_262, var_95, var_4, var_263, var_rule, var_56, var_events, var_active, var_stop_reason);
            if (var_267) {
                // running = False                                                            <L 1003>
            }
            var_269 = wp::where(var_267, var_268, var_264);
            // update_weights(weights, column_weights, window_bonds, w, lanes, span, spring_weight)       <L 1004>
            _chebyshev_kernel__locals__update_weights_8(var_weights, var_column_weights, var_10, var_95, var_4, var_39, var_49);
            // new_tip = follow_tip(state, bonds, scratch, wake, base, w, lanes, layout, t, tip, rule.crack_row,       <L 1005>
            var_270 = &((var_rule).crack_row);
            // top_offset[r], top_speed[r], stop_time[r])                                     <L 1006>
            var_271 = wp::address(var_top_offset, var_0);
            var_272 = wp::address(var_top_speed, var_0);
            var_273 = wp::address(var_stop_time, var_0);
            var_275 = wp::load(var_270);
            var_277 = wp::load(var_271, var_top_offset, var_276);
            var_279 = wp::load(var_272, var_top_speed, var_278);
            var_281 = wp::load(var_273, var_stop_time, var_280);
            var_274 = follow_tip_0(var_state, var_bonds, var_7, var_wake, var_262, var_95, var_4, var_layout, var_263, var_56, var_275, var_277, var_279, var_281);
        }
        var_282 = wp::where(var_266, var_269, var_264);
        var_283 = wp::where(var_266, var_274, var_265);
        // if new_tip != tip:                                                                 <L 1008>
        var_284 = (var_283 != var_56);
        if (var_284) {
            // if last_advance >= wp.float64(0.0):                                            <L 1009>
            var_285 = 0.0;
            var_286 = (var_75 >= var_285);
            if (var_286) {
                // interval = t - last_advance                                                <L 1010>
                var_287 = wp::sub(var_263, var_75);
            }
            var_288 = wp::where(var_286, var_287, var_80);
            // last_advance = t                                                               <L 1011>
            var_289 = wp::copy(var_263);
            // tip = new_tip                                                                  <L 1012>
            var_290 = wp::copy(var_283);
            // loaded = 1                                                                     <L 1013>
        }
        var_292 = wp::where(var_284, var_290, var_56);
        var_293 = wp::where(var_284, var_289, var_75);
        var_294 = wp::where(var_284, var_288, var_80);
        var_295 = wp::where(var_284, var_291, var_101);
        // planned = tables.longest                                                           <L 1014>
        var_296 = &((var_tables).longest);
        var_298 = wp::load(var_296);
        var_297 = wp::copy(var_298);
        // if interval > wp.float64(0.0):                                                     <L 1015>
        var_299 = 0.0;
        var_300 = (var_294 > var_299);
        if (var_300) {
            // planned = wp.min(wp.max(last_advance + wp.float64(PREDICTION_MARGIN) * interval - t,       <L 1016>
            var_302 = 1.05;
            var_303 = wp::mul(var_302, var_294);
            var_304 = wp::add(var_293, var_303);
            var_305 = wp::sub(var_304, var_263);
            // wp.float64(SHORTEST_FRACTION) * interval), tables.longest)                     <L 1017>
            var_307 = 0.25;
            var_308 = wp::mul(var_307, var_294);
            var_309 = wp::max(var_305, var_308);
            var_310 = &((var_tables).longest);
            var_312 = wp::load(var_310);
            var_311 = wp::min(var_309, var_312);
        }
        var_313 = wp::where(var_300, var_311, var_297);
        // if lane == 0:                                                                      <L 1018>
        var_315 = (var_1 == var_314);
        if (var_315) {
            // window_tip[r] = tip                                                            <L 1019>
            wp::array_store(var_window_tip, var_0, var_292);
            // advance[r, 0] = last_advance                                                   <L 1020>
            wp::array_store(var_advance, var_0, var_316, var_293);
            // advance[r, 1] = interval                                                       <L 1021>
            wp::array_store(var_advance, var_0, var_317, var_294);
            // step[r] = planned                                                              <L 1022>
            wp::array_store(var_step, var_0, var_313);
        }
        wp::assign(var_56, var_292);
        wp::assign(var_61, var_282);
        wp::assign(var_66, var_263);
        wp::assign(var_70, var_313);
        wp::assign(var_75, var_293);
        wp::assign(var_80, var_294);
        wp::assign(var_87, var_261);
        wp::assign(var_89, var_295);
        wp::assign(var_90, var_95);
        goto start_for_0;
    end_for_0:;
    // leave_launch(state, bonds, scratch, wake, stop_reason, held * section, w, lanes, entered, running, loaded, t,       <L 1023>
    var_318 = wp::mul(var_87, var_24);
    // min_step, events)                                                                      <L 1024>
    leave_launch_0(var_state, var_bonds, var_7, var_wake, var_stop_reason, var_318, var_90, var_4, var_64, var_61, var_89, var_66, var_min_step, var_events);
}



struct _chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_block_payload_forward
{
    wp_args__chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb* args;
    wp::tile_shared_storage_t* tile_mem;
    size_t block_first;
};

static void _chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_block_thunk_forward(
    void* dim_ptr, size_t, int lane, void* payload_ptr)
{
    wp::launch_bounds_t<2>* dim = (wp::launch_bounds_t<2>*)dim_ptr;
    _chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_block_payload_forward* payload = (_chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_block_payload_forward*)payload_ptr;
    wp::tile_shared_storage_t::bind(payload->tile_mem);
    const size_t task_index = payload->block_first + (size_t)lane;
    _chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_kernel_forward<false>(*dim, task_index, payload->args);
}

extern "C" {

// Python CPU entry points
WP_API void _chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb *_wp_args)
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
        _chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_block_payload_forward payload = { _wp_args, &tile_mem, block_first };
        if (!wp_cpu_run_block(
                WP_TILE_BLOCK_DIM, active_count, &_chebyshev_kernel__locals__multi_window_chebyshev_aa648ccb_cpu_block_thunk_forward, dim, block_id, &payload))
            return;
        block_first += (size_t)active_count;
        ++block_id;
    }
}

} // extern C

