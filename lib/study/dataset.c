/* The dataset table: every column's name, unit, type and meaning in one list, printed as the
 * CSV's header comments, as its schema, and filled row by row. */
#include "sweep.h"
#include "io/study_vars.h"

#include <string.h>

typedef enum kind { K_INT, K_NUM, K_TEXT, K_BOOL } kind;

typedef struct column {
    const char *name, *unit;
    kind type;
    const char *meaning;
} column;

/* the columns before the variables */
static const column head_cols[] = {
    {"fall", "", K_INT, "index of the fall in the design, from 0"},
    {"status", "", K_TEXT, "ok; nonfinite: the simulation blew up; unstable: the step cannot "
                           "integrate the scenario's gains or floor on this body; unbalanced: no "
                           "stance over the feet for this body (labels empty unless ok)"},
    {"end", "", K_TEXT, "why the fall ended: rest (the body came to rest) or duration"},
};

/* the labels, after the variables */
static const column label_cols[] = {
    {"time", "s", K_NUM, "simulated time of the fall"},
    {"damage", "N", K_NUM, "D = sum of w_i times the peak vertical floor force of link i"},
    {"first_part", "", K_TEXT, "first link to hit the floor (the feet, touching from the start, "
                               "excluded); empty when none did"},
    {"first_impact_time", "s", K_NUM, "time of that first impact from the start"},
    {"time_to_impact", "s", K_NUM, "time from the push's start to that first impact"},
    {"first_impact_speed", "m/s", K_NUM, "downward speed of that link's centre of mass then"},
    {"direction", "", K_TEXT, "fall direction from the centre of mass's horizontal travel: "
                              "forward, backward, left, right, or none (under 5 cm)"},
    {"direction_azimuth", "deg", K_NUM, "azimuth of that travel, counterclockwise from forward"},
    {"com_travel", "m", K_NUM, "horizontal travel of the whole-body centre of mass"},
    {"head_hic15", "", K_NUM, "head injury criterion over 15 ms windows, from the head's "
                              "centre-of-mass acceleration at the physics rate"},
    {"head_hic15_t1", "s", K_NUM, "start of the HIC15 window"},
    {"head_hic15_t2", "s", K_NUM, "end of the HIC15 window"},
    {"head_p_ais3", "", K_NUM, "probability of an AIS >= 3 head injury from HIC15, Prasad-Mertz "
                               "(1985) logistic curve"},
    {"head_peak_accel", "m/s^2", K_NUM, "peak head centre-of-mass acceleration, gravity removed"},
    {"head_touched", "", K_BOOL, "1 when the head touched the floor"},
    {"hip_force", "N", K_NUM, "largest peak vertical floor force on the pelvis and thighs"},
    {"hip_link", "", K_TEXT, "link it was on"},
    {"hip_ratio", "", K_NUM, "hip_force over the femoral fracture threshold (factor of risk)"},
    {"hip_fracture", "", K_BOOL, "1 when hip_force reaches the femoral fracture threshold"},
    {"wrist_force", "N", K_NUM, "largest peak vertical floor force on a hand"},
    {"wrist_link", "", K_TEXT, "link it was on"},
    {"wrist_ratio", "", K_NUM, "wrist_force over the distal radius fracture threshold"},
    {"wrist_fracture", "", K_BOOL, "1 when wrist_force reaches the distal radius threshold"},
    {"imu_file", "", K_TEXT, "the fall's IMU samples, relative to the table; empty without IMU"},
};

/* per link, after the labels */
static const column link_cols[] = {
    {"peak_force", "N", K_NUM, "peak vertical floor force on the link"},
    {"impulse", "N s", K_NUM, "impulse of the vertical floor force on the link"},
    {"first_impact", "s", K_NUM, "first floor contact after the start (0: from the start; "
                                 "empty: never)"},
    {"impact_speed", "m/s", K_NUM, "downward speed of the link's centre of mass at that contact"},
};

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

static const char *type_name(kind k)
{
    return k == K_INT ? "integer" : k == K_NUM ? "number" : k == K_BOOL ? "boolean" : "string";
}

/* calls emit for every column in order */
typedef void (*emit_fn)(FILE *out, int index, const char *prefix, const column *c, int last);

static void each_column(FILE *out, const tn_study *st, emit_fn emit)
{
    const tn_model *m = &st->base.model;
    int i, k, n = 0, total = COUNT(head_cols) + TN_VAR_COUNT + COUNT(label_cols) +
                                m->nlink * COUNT(link_cols);
    for (i = 0; i < COUNT(head_cols); i++, n++)
        emit(out, n, "", &head_cols[i], n == total - 1);
    for (i = 0; i < TN_VAR_COUNT; i++, n++) {
        const tni_study_var_info *v = &tni_study_vars[i];
        column c;
        c.name = v->column;
        c.unit = v->unit;
        c.type = v->text ? K_TEXT : K_NUM;
        c.meaning = v->meaning;
        emit(out, n, "", &c, n == total - 1);
    }
    for (i = 0; i < COUNT(label_cols); i++, n++)
        emit(out, n, "", &label_cols[i], n == total - 1);
    for (k = 0; k < m->nlink; k++)
        for (i = 0; i < COUNT(link_cols); i++, n++)
            emit(out, n, m->link_name[k], &link_cols[i], n == total - 1);
}

static void emit_comment(FILE *out, int index, const char *prefix, const column *c, int last)
{
    (void)index;
    (void)last;
    fprintf(out, "# %s%s%s: %s%s%s%s\n", prefix, prefix[0] ? "_" : "", c->name, c->meaning,
            c->unit[0] ? " (" : "", c->unit, c->unit[0] ? ")" : "");
}

static void emit_name(FILE *out, int index, const char *prefix, const column *c, int last)
{
    fprintf(out, "%s%s%s%s%s", index ? "," : "", prefix, prefix[0] ? "_" : "", c->name,
            last ? "\n" : "");
}

static void emit_schema(FILE *out, int index, const char *prefix, const column *c, int last)
{
    fprintf(out, "%s    {\"name\": \"%s%s%s\", \"type\": \"%s\", \"unit\": \"%s\", "
                 "\"description\": \"%s\"}%s",
            index ? ",\n" : "", prefix, prefix[0] ? "_" : "", c->name, type_name(c->type),
            c->unit, c->meaning, last ? "\n" : "");
}

void tnl_dataset_header(FILE *out, const tn_study *st)
{
    fprintf(out, "# tentou study dataset: one row per simulated fall of %s\n", st->path);
    fprintf(out, "# design: %s, %ld falls, seed %llu; hip threshold %g N, wrist threshold %g N; "
                 "floor forces depend on the floor's stiffness and damping (columns "
                 "floor_stiffness, floor_damping)\n",
            st->design == TN_DESIGN_GRID     ? "grid"
            : st->design == TN_DESIGN_RANDOM ? "random"
                                             : "lhs",
            st->samples, (unsigned long long)st->seed, st->hip_threshold, st->wrist_threshold);
    fprintf(out, "# columns (unit in parentheses), also in falls.schema.json:\n");
    each_column(out, st, emit_comment);
    each_column(out, st, emit_name);
}

void tnl_dataset_schema(FILE *out, const tn_study *st)
{
    fprintf(out, "{\n  \"table\": \"falls.csv\",\n  \"comment_prefix\": \"#\",\n"
                 "  \"fields\": [\n");
    each_column(out, st, emit_schema);
    fprintf(out, "  ]\n}\n");
}

/* a text value with the CSV's separators replaced */
static void text(FILE *out, const char *s)
{
    fputc(',', out);
    for (; *s; s++)
        fputc(*s == ',' || *s == '"' || *s == '\n' ? '_' : *s, out);
}

static void num(FILE *out, double x)
{
    fprintf(out, ",%.9g", x);
}

void tnl_dataset_row(FILE *out, const tn_study *st, long i, const tn_fall_values *fv,
                     const tnl_fall *f)
{
    const tn_model *m = &st->base.model;
    const tn_labels *lab = &f->labels;
    const tn_damage *d = &f->damage;
    int id, l, ok = f->status == TN_OK;
    fprintf(out, "%ld", i);
    text(out, ok ? "ok" : f->status == TN_ERR_NONFINITE ? "nonfinite"
                        : f->status == TN_ERR_MODEL ? "unbalanced" : "unstable");
    text(out, f->end == TN_END_REST ? "rest" : "duration");
    for (id = 0; id < TN_VAR_COUNT; id++) {
        if (id == TN_VAR_STATURE)
            num(out, f->stature);
        else if (id == TN_VAR_MASS)
            num(out, f->mass);
        else if (tni_study_vars[id].text)
            text(out, st->text_label[(int)fv->v[id]]);
        else
            num(out, fv->v[id]);
    }
    if (!ok) { /* the labels of a blown-up simulation mean nothing: empty */
        int n = COUNT(label_cols) + m->nlink * COUNT(link_cols);
        for (l = 0; l < n; l++)
            fputc(',', out);
        fputc('\n', out);
        return;
    }
    num(out, f->time);
    num(out, d->damage);
    text(out, lab->first_link >= 0 ? m->link_name[lab->first_link] : "");
    if (lab->first_link >= 0) {
        num(out, lab->first_time);
        num(out, lab->first_time - f->push_start);
        num(out, lab->first_speed);
    } else {
        fputs(",,,", out);
    }
    text(out, tn_fall_direction_name(lab->direction));
    num(out, lab->direction_deg);
    num(out, lab->com_travel);
    num(out, lab->hic15);
    num(out, d->hic_t1);
    num(out, d->hic_t2);
    num(out, lab->p_ais3);
    num(out, d->head_peak_accel);
    fprintf(out, ",%d", lab->head_touched);
    num(out, lab->hip_force);
    text(out, lab->hip_link >= 0 ? m->link_name[lab->hip_link] : "");
    num(out, lab->hip_force / st->hip_threshold);
    fprintf(out, ",%d", lab->hip_force >= st->hip_threshold);
    num(out, lab->wrist_force);
    text(out, lab->wrist_link >= 0 ? m->link_name[lab->wrist_link] : "");
    num(out, lab->wrist_force / st->wrist_threshold);
    fprintf(out, ",%d", lab->wrist_force >= st->wrist_threshold);
    if (st->has_imu)
        fprintf(out, ",imu/%06ld.csv", i);
    else
        fputc(',', out);
    for (l = 0; l < m->nlink; l++) {
        num(out, d->link_peak_force[l]);
        num(out, d->link_impulse[l]);
        if (d->link_first_impact[l] >= 0)
            num(out, d->link_first_impact[l]);
        else
            fputc(',', out);
        num(out, d->link_impact_speed[l]);
    }
    fputc('\n', out);
}

tn_status tnl_row_write(const tn_study *st, const char *dir, long i, const tn_fall_values *fv,
                        const tnl_fall *f, tn_error *err)
{
    char path[TN_PATH_MAX + 32];
    tn_atomic_file af;
    tn_status e;
    tnl_fall_path(path, sizeof path, dir, "rows", i, ".csv");
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    af.no_sync = 1; /* a row lost to a power cut is found and redone on resume */
    tnl_dataset_row(af.fp, st, i, fv, f);
    return tn_atomic_commit(&af, err);
}
