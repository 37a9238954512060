/* The FMI 2.0 co-simulation slave of a fall: the shared library `tentou fmu` packs as
 * binaries/linux64/<id>.so. At instantiation it loads the scenario and range table from the
 * FMU's resources (resources/tentou-fmu.txt names them), prepares it as `tentou fall` does, and
 * checks that the result is the scenario the model description was written for (the GUID is
 * its fingerprint). Each fmi2DoStep takes the model's fixed steps up to the next
 * communication point -- exactly the steps of `tentou fall`, with the torque inputs added.
 * States can be saved, restored and serialized. Errors go to the environment's logger. */
#include "fmi2.h"
#include "sim.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MODE_INSTANTIATED, MODE_INIT, MODE_STEP, MODE_TERMINATED, MODE_ERROR };

typedef struct instance {
    fmi2CallbackFunctions cb;
    char name[128];
    int logging, mode;
    tnf_sim x;
} instance;

/* what a saved FMU state holds: everything a step reads or writes */
typedef struct snapshot {
    char magic[8];
    size_t size;
    tn_state s;
    tn_damage d;
    tn_control c;
    tn_input in;
    double tau[TN_MAX_DOFS];
    int mode;
} snapshot;

static const char snapshot_magic[8] = "tnfmu01";

static void say(instance *f, fmi2Status status, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    if (!f->cb.logger || (status == fmi2OK && !f->logging))
        return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    f->cb.logger(f->cb.componentEnvironment, f->name, status,
                 status == fmi2OK ? "logAll" : "logStatusError", "%s", msg);
}

static fmi2Status fail(instance *f, const char *fmt, const char *what)
{
    say(f, fmi2Error, fmt, what);
    return fmi2Error;
}

/* ---- instantiation: the scenario from the resources ---- */

/* the folder of a file: URI ("file:///a/b", "file:/a/b", percent escapes), into out */
static int uri_path(const char *uri, char *out, size_t size)
{
    size_t n = 0;
    if (!strncmp(uri, "file://", 7))
        uri += 7;
    else if (!strncmp(uri, "file:", 5))
        uri += 5;
    for (; *uri && n + 1 < size; uri++) {
        unsigned hex;
        if (uri[0] == '%' && sscanf(uri + 1, "%2x", &hex) == 1) {
            out[n++] = (char)hex;
            uri += 2;
        } else {
            out[n++] = *uri;
        }
    }
    out[n] = '\0';
    while (n > 1 && out[n - 1] == '/')
        out[--n] = '\0';
    return *uri ? -1 : 0;
}

/* resources/tentou-fmu.txt: "scenario: PATH" and "ranges: PATH", relative to resources/ */
static int read_manifest(const char *dir, char *scenario, char *ranges, size_t size)
{
    char path[4200], line[4200];
    FILE *fp;
    snprintf(path, sizeof path, "%s/tentou-fmu.txt", dir);
    if (!(fp = fopen(path, "r")))
        return -1;
    scenario[0] = ranges[0] = '\0';
    while (fgets(line, sizeof line, fp)) {
        char *value = strchr(line, ':');
        line[strcspn(line, "\n")] = '\0';
        if (line[0] == '#' || !value)
            continue;
        *value++ = '\0';
        while (*value == ' ')
            value++;
        if (!strcmp(line, "scenario"))
            snprintf(scenario, size, "%s/%s", dir, value);
        else if (!strcmp(line, "ranges") && *value)
            snprintf(ranges, size, "%s/%s", dir, value);
    }
    fclose(fp);
    return scenario[0] ? 0 : -1;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn)
{
    char dir[4096], scenario[4200], ranges[4200], guid[64], msg[1200];
    instance *f;
    tn_error err;
    (void)visible;
    if (!functions || !(f = calloc(1, sizeof *f)))
        return NULL;
    memcpy(&f->cb, functions, sizeof f->cb);
    snprintf(f->name, sizeof f->name, "%s", instanceName ? instanceName : "fall");
    f->logging = loggingOn;
    tn_error_clear(&err);
    if (fmuType != fmi2CoSimulation) {
        say(f, fmi2Error, "this FMU is for co-simulation only");
    } else if (!fmuResourceLocation || uri_path(fmuResourceLocation, dir, sizeof dir) ||
               read_manifest(dir, scenario, ranges, sizeof scenario)) {
        say(f, fmi2Error, "no resources/tentou-fmu.txt at '%s'",
            fmuResourceLocation ? fmuResourceLocation : "(none)");
    } else if (tnf_sim_init(&f->x, scenario, ranges[0] ? ranges : NULL, &err) != TN_OK) {
        tn_error_format(&err, msg, sizeof msg);
        say(f, fmi2Error, "%s", msg);
    } else {
        tnf_sim_guid(&f->x, guid, sizeof guid);
        if (fmuGUID && !strcmp(guid, fmuGUID)) {
            f->mode = MODE_INSTANTIATED;
            return f;
        }
        say(f, fmi2Error, "the resources give the scenario %s, not the model description's %s "
            "(changed resources, or an FMU made by another build of tentou?)", guid,
            fmuGUID ? fmuGUID : "(none)");
    }
    tnf_sim_free(&f->x);
    free(f);
    return NULL;
}

void fmi2FreeInstance(fmi2Component c)
{
    instance *f = c;
    if (!f)
        return;
    tnf_sim_free(&f->x);
    free(f);
}

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    (void)nCategories, (void)categories;
    ((instance *)c)->logging = loggingOn;
    return fmi2OK;
}

/* ---- the mode machine ---- */

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    instance *f = c;
    (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
    if (f->mode != MODE_INSTANTIATED)
        return fail(f, "%s: only right after instantiation", "fmi2SetupExperiment");
    if (startTime != 0.0)
        return fail(f, "%s: a fall starts at time 0", "fmi2SetupExperiment");
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    instance *f = c;
    if (f->mode != MODE_INSTANTIATED)
        return fail(f, "%s: only after instantiation", "fmi2EnterInitializationMode");
    f->mode = MODE_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    instance *f = c;
    tn_error err;
    if (f->mode != MODE_INIT)
        return fail(f, "%s: not in initialization mode", "fmi2ExitInitializationMode");
    tn_error_clear(&err);
    if (tnf_sim_restart(&f->x, &err) != TN_OK) {
        f->mode = MODE_ERROR;
        return fail(f, "%s", err.message);
    }
    f->mode = MODE_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    ((instance *)c)->mode = MODE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    instance *f = c;
    tnf_sim *x = &f->x;
    tn_error err;
    x->c = x->sc.control;
    memcpy(x->in.push, x->sc.push, sizeof x->in.push);
    memset(x->tau, 0, sizeof x->tau);
    tn_error_clear(&err);
    if (tnf_sim_restart(x, &err) != TN_OK)
        return fail(f, "%s", err.message);
    f->mode = MODE_INSTANTIATED;
    return fmi2OK;
}

/* ---- values ---- */

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[])
{
    instance *f = c;
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (vr[i] >= (fmi2ValueReference)f->x.nvar)
            return fail(f, "fmi2GetReal: %s", "no variable has this value reference");
        value[i] = *f->x.var[vr[i]].slot;
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[])
{
    instance *f = c;
    size_t i;
    for (i = 0; i < nvr; i++) {
        const tnf_var *v;
        if (vr[i] >= (fmi2ValueReference)f->x.nvar)
            return fail(f, "fmi2SetReal: %s", "no variable has this value reference");
        v = &f->x.var[vr[i]];
        if (v->causality == TNF_OUTPUT)
            return fail(f, "fmi2SetReal: %s is an output", v->name);
        if (v->causality == TNF_PARAMETER && !v->tunable && f->mode >= MODE_STEP)
            return fail(f, "fmi2SetReal: %s is fixed after initialization", v->name);
        *v->slot = value[i];
    }
    return fmi2OK;
}

static fmi2Status no_such(fmi2Component c, size_t nvr, const char *what)
{
    return nvr ? fail(c, "%s: this FMU has only Real variables", what) : fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[])
{
    (void)vr, (void)value;
    return no_such(c, nvr, "fmi2GetInteger");
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[])
{
    (void)vr, (void)value;
    return no_such(c, nvr, "fmi2GetBoolean");
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[])
{
    (void)vr, (void)value;
    return no_such(c, nvr, "fmi2GetString");
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    (void)vr, (void)value;
    return no_such(c, nvr, "fmi2SetInteger");
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    (void)vr, (void)value;
    return no_such(c, nvr, "fmi2SetBoolean");
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[])
{
    (void)vr, (void)value;
    return no_such(c, nvr, "fmi2SetString");
}

/* ---- stepping ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    instance *f = c;
    tnf_sim *x = &f->x;
    double h = x->sc.model.opt.timestep, end = currentCommunicationPoint + communicationStepSize;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (f->mode != MODE_STEP)
        return fail(f, "%s: not in step mode", "fmi2DoStep");
    if (!(communicationStepSize >= 0.0) || currentCommunicationPoint > x->s->time + 0.5 * h ||
        currentCommunicationPoint < x->s->time - 0.5 * h)
        return fail(f, "%s: the step must start at the FMU's time and not go back", "fmi2DoStep");
    /* the model's fixed steps up to the step boundary nearest the communication point */
    while (x->s->time + 0.5 * h < end) {
        if (tnf_sim_step(x) != TN_OK) {
            f->mode = MODE_ERROR;
            say(f, fmi2Error, "the simulation became non-finite at t = %.6g s", x->s->time);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return fail(c, "%s: steps are never asynchronous", "fmi2CancelStep");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                       size_t nvr, const fmi2Integer order[],
                                       const fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return fail(c, "%s: inputs are held constant over a step", "fmi2SetRealInputDerivatives");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return fail(c, "%s: not provided", "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown;
    (void)dvUnknown;
    return fail(c, "%s: not provided", "fmi2GetDirectionalDerivative");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)s, (void)value;
    return fail(c, "%s: steps are never asynchronous", "fmi2GetStatus");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    instance *f = c;
    if (s != fmi2LastSuccessfulTime)
        return fail(f, "%s: only fmi2LastSuccessfulTime", "fmi2GetRealStatus");
    *value = f->x.s->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s, (void)value;
    return fail(c, "%s: none", "fmi2GetIntegerStatus");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    instance *f = c;
    if (s != fmi2Terminated)
        return fail(f, "%s: only fmi2Terminated", "fmi2GetBooleanStatus");
    *value = fmi2False; /* the fall never ends the simulation itself */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)s, (void)value;
    return fail(c, "%s: none", "fmi2GetStringStatus");
}

/* ---- saved states ---- */

static void save(const instance *f, snapshot *p)
{
    memcpy(p->magic, snapshot_magic, sizeof p->magic);
    p->size = sizeof *p;
    p->s = *f->x.s;
    p->d = f->x.d;
    p->c = f->x.c;
    p->in = f->x.in;
    p->in.control = NULL;
    memcpy(p->tau, f->x.tau, sizeof p->tau);
    p->mode = f->mode;
}

static void restore(instance *f, const snapshot *p)
{
    *f->x.s = p->s;
    f->x.s->work.kin_model = NULL; /* recomputed at the next step, to the same bits */
    f->x.d = p->d;
    f->x.c = p->c;
    f->x.in = p->in;
    f->x.in.control = &f->x.c;
    memcpy(f->x.tau, p->tau, sizeof f->x.tau);
    f->mode = p->mode;
    tnf_sim_outputs(&f->x);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    snapshot *p = *state ? *state : malloc(sizeof *p);
    if (!p)
        return fail(c, "%s: out of memory", "fmi2GetFMUstate");
    save(c, p);
    *state = p;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    const snapshot *p = state;
    if (!p || memcmp(p->magic, snapshot_magic, sizeof p->magic) || p->size != sizeof *p)
        return fail(c, "%s: not a state of this FMU", "fmi2SetFMUstate");
    restore(c, p);
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)c;
    if (state) {
        free(*state);
        *state = NULL;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    (void)c, (void)state;
    *size = sizeof(snapshot);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[],
                                 size_t size)
{
    if (!state || size < sizeof(snapshot))
        return fail(c, "%s: the buffer is too small", "fmi2SerializeFMUstate");
    memcpy(serializedState, state, sizeof(snapshot));
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *state)
{
    snapshot *p;
    if (size != sizeof *p || memcmp(serializedState, snapshot_magic, sizeof snapshot_magic))
        return fail(c, "%s: not a serialized state of this FMU", "fmi2DeSerializeFMUstate");
    if (!(p = malloc(sizeof *p)))
        return fail(c, "%s: out of memory", "fmi2DeSerializeFMUstate");
    memcpy(p, serializedState, sizeof *p);
    p->s.work.kin_model = NULL;
    *state = p;
    return fmi2OK;
}
