"""bpy.ops.texgraph.bake(): synchronous when executed (background mode, scripts, farm jobs); from the
UI (invoke) a modal timer reads a few frames per tick and a worker thread evaluates, with progress in
the status bar; Esc cancels."""
import threading

import bpy

from . import bake, checks, runtime


def _report_warnings(op, job):
    for w in job.warnings:
        op.report({"WARNING"}, w)
        print("texgraph: warning:", w)


class TEXGRAPH_OT_bake(bpy.types.Operator):
    bl_idname = "texgraph.bake"
    bl_label = "Bake Scratches"
    bl_description = "Bake scratch and wear maps from the animation onto the scratchee's material"
    bl_options = {"REGISTER"}

    _timer = None
    _job = None
    _thread = None

    @classmethod
    def poll(cls, context):
        return context.scene is not None

    def _start(self, context):
        try:
            return bake.BakeJob(context)
        except (bake.BakeError, RuntimeError) as e:
            self.report({"ERROR"}, str(e))
            return None

    def execute(self, context):
        job = self._start(context)
        if job is None:
            return {"CANCELLED"}
        try:
            job.read()
            job.prepare()
            job.evaluate()
            job.apply()
        except bake.BakeError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        _report_warnings(self, job)
        self.report({"INFO"}, job.summary())
        print(job.summary())
        return {"FINISHED"}

    def invoke(self, context, event):
        if bpy.app.background:
            return self.execute(context)
        job = self._start(context)
        if job is None:
            return {"CANCELLED"}
        self._job = job
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.05, window=context.window)
        wm.progress_begin(0, 100)
        wm.modal_handler_add(self)
        self._status(context, "reading the animation")
        return {"RUNNING_MODAL"}

    def _status(self, context, what):
        s = context.scene.texgraph
        s.progress = self._job.progress
        s.status = what
        context.workspace.status_text_set(f"texgraph: {what} ({100 * self._job.progress:.0f}%) - Esc cancels")
        context.window_manager.progress_update(int(100 * self._job.progress))
        for area in context.screen.areas:
            area.tag_redraw()

    def _finish(self, context, result, message=None, level="INFO"):
        wm = context.window_manager
        wm.event_timer_remove(self._timer)
        wm.progress_end()
        context.workspace.status_text_set(None)
        context.scene.texgraph.status = ""
        context.scene.texgraph.progress = 0.0
        if message:
            self.report({level}, message)
        return result

    def modal(self, context, event):
        job = self._job
        if event.type == "ESC":
            job.cancel.cancel()
            if self._thread is None:
                if job.reader is not None and not job.reader.done:
                    job.reader.restore_frame()
                return self._finish(context, {"CANCELLED"}, "texgraph: cancelled", "WARNING")
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        try:
            if self._thread is None:
                if not job.read(frames_per_step=2):
                    self._status(context, f"reading frame {job.reader.next}/{len(job.reader.frames)}")
                    return {"RUNNING_MODAL"}
                job.prepare()
                self._thread = threading.Thread(target=job.evaluate, name="texgraph bake", daemon=True)
                self._thread.start()
                self._status(context, "evaluating")
                return {"RUNNING_MODAL"}
            if self._thread.is_alive():
                self._status(context, "evaluating")
                return {"RUNNING_MODAL"}
            job.apply()
        except bake.BakeError as e:
            return self._finish(context, {"CANCELLED"}, f"texgraph: {e}", "ERROR")
        _report_warnings(self, job)
        return self._finish(context, {"FINISHED"}, job.summary())


class TEXGRAPH_OT_suggest_threshold(bpy.types.Operator):
    bl_idname = "texgraph.suggest_threshold"
    bl_label = "Suggest Threshold"
    bl_description = "Set the threshold to 1% of the smaller of the parts' sizes"

    def execute(self, context):
        s = context.scene.texgraph
        scratchers, scratchee = bake.resolve_parts(context, s)
        if scratchee is None or not scratchers:
            self.report({"ERROR"}, "pick a scratcher and a scratchee first")
            return {"CANCELLED"}
        s.threshold = checks.suggested_threshold(scratchers, scratchee)
        return {"FINISHED"}


class TEXGRAPH_OT_use_selection(bpy.types.Operator):
    bl_idname = "texgraph.use_selection"
    bl_label = "From Selection"
    bl_description = "Scratchee: the active object; scratcher: the other selected object"

    def execute(self, context):
        s = context.scene.texgraph
        s.scratchee = context.active_object
        others = [o for o in context.selected_objects if o != context.active_object]
        s.scratcher = others[0] if len(others) == 1 else None
        return {"FINISHED"}


classes = (TEXGRAPH_OT_bake, TEXGRAPH_OT_suggest_threshold, TEXGRAPH_OT_use_selection)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
