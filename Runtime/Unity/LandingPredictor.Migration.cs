using UnityEngine;

namespace Touchdown
{
    // Predictors saved with 0.1.0 keep their settings. 0.1.0 serialized eighteen settings as fields of the component
    // (m_MotionModel, m_TimeStep, ..., m_ImminentLeadTime); they now live in m_Settings, and FormerlySerializedAs cannot follow
    // a field into a nested struct. So the old fields stay, under their old names and types, as hidden fields only loading reads:
    //
    //   OnAfterDeserialize (Unity has written the file's values into the fields; before Awake):
    //     if m_SerializedVersion < 1 and a legacy field holds a value:  copy the legacy values into m_Settings, Validate
    //     m_SerializedVersion = 1; the legacy fields back to "absent"
    //   OnBeforeSerialize (Unity is about to read the fields): m_SerializedVersion = 1; the legacy fields "absent"
    //
    // Telling 0.1.0 data from data that merely lacks the fields: a field missing from the file keeps its initializer, so the
    // initializers are values 0.1.0 never wrote. A float (and each component of a Vector2) starts at -Infinity (0.1.0's
    // OnValidate clamped every float into a finite range); MaxSteps and the enums start at -1 (0.1.0 kept MaxSteps >= 1, and
    // every enum starts at 0). Unity writes every serialized field, so a 0.1.0 file holds all eighteen: any one holding a value
    // marks the file as 0.1.0. A LayerMask or a bool has no value to spare (every mask is valid), so GroundLayers,
    // IncludeTriggers and OneWayPlatforms start at their defaults and are copied only when the others mark the file as 0.1.0,
    // which always wrote them. A legacy value still "absent" (a hand-trimmed file) leaves m_Settings' value, the default.
    //
    // The version makes this happen once: data written by this version (m_SerializedVersion: 1, the legacy fields at -Infinity
    // and -1) never migrates, so a stray legacy value cannot override m_Settings. Data written after the move but before the
    // version existed (no m_SerializedVersion, no legacy fields: the sample scene) reads as version 0 with nothing to migrate.
    // A migrated object is written in the new layout the next time its scene or prefab is saved. The callbacks may run on
    // Unity's loading thread: they touch only this component's fields, allocate nothing and cannot throw; a bad legacy value
    // goes through PredictorSettings.Validate as an inspector edit does (out of range: clamped; NaN: the default).
    // Not covered: an override of an old field recorded on a prefab instance, if Unity applies it to prefab data already
    // written at version 1 (the twin loads no prefabs).
    public sealed partial class LandingPredictor : ISerializationCallbackReceiver
    {
        // 0: written by 0.1.0 or before the migration existed; 1: m_Settings holds the settings, the legacy fields are unused.
        const int k_SerializedVersion = 1;

        // The initial value of a legacy int or enum field: absent from the file.
        const int k_Absent = -1;

        // The initial value of a legacy float (and of each component of a legacy Vector2): absent from the file. Not NaN: NaN is
        // unequal to itself, so a comparison of saved data (a prefab instance against its prefab) could see it as changed.
        const float k_AbsentFloat = float.NegativeInfinity;

        static readonly Vector2 k_AbsentVector = new Vector2(k_AbsentFloat, k_AbsentFloat);

        // The initial value of the legacy fields that have no value to spare: the defaults.
        static readonly PredictorSettings k_LegacyDefaults = PredictorSettings.Default;

        [SerializeField, HideInInspector]
        int m_SerializedVersion;

        [SerializeField, HideInInspector] MotionModel m_MotionModel = (MotionModel)k_Absent;
        [SerializeField, HideInInspector] float m_TimeStep = k_AbsentFloat;
        [SerializeField, HideInInspector] int m_MaxSteps = k_Absent;
        [SerializeField, HideInInspector] float m_MaxTime = k_AbsentFloat;
        [SerializeField, HideInInspector] float m_TerminalSpeed = k_AbsentFloat;
        [SerializeField, HideInInspector] float m_RiseGravityMultiplier = k_AbsentFloat;
        [SerializeField, HideInInspector] float m_FallGravityMultiplier = k_AbsentFloat;
        [SerializeField, HideInInspector] LayerMask m_GroundLayers = k_LegacyDefaults.GroundLayers;
        [SerializeField, HideInInspector] CastShape m_CastShape = (CastShape)k_Absent;
        [SerializeField, HideInInspector] Vector2 m_ProbeOffset = k_AbsentVector;
        [SerializeField, HideInInspector] float m_ProbeRadius = k_AbsentFloat;
        [SerializeField, HideInInspector] Vector2 m_ProbeSize = k_AbsentVector;
        [SerializeField, HideInInspector] CapsuleDirection2D m_CapsuleDirection = (CapsuleDirection2D)k_Absent;
        [SerializeField, HideInInspector] float m_MaxGroundAngle = k_AbsentFloat;
        [SerializeField, HideInInspector] bool m_IncludeTriggers = k_LegacyDefaults.IncludeTriggers;
        [SerializeField, HideInInspector] bool m_OneWayPlatforms = k_LegacyDefaults.OneWayPlatforms;
        [SerializeField, HideInInspector] PredictionUpdateMode m_UpdateMode = (PredictionUpdateMode)k_Absent;
        [SerializeField, HideInInspector] float m_ImminentLeadTime = k_AbsentFloat;

        void ISerializationCallbackReceiver.OnBeforeSerialize()
        {
            m_SerializedVersion = k_SerializedVersion;
            ForgetLegacyFields();
        }

        void ISerializationCallbackReceiver.OnAfterDeserialize()
        {
            if (m_SerializedVersion < k_SerializedVersion)
            {
                if (HoldsLegacyValue())
                    MigrateLegacyFields();
                m_SerializedVersion = k_SerializedVersion;
            }
            ForgetLegacyFields();
        }

        bool HoldsLegacyValue() =>
            m_MotionModel >= 0 || m_MaxSteps >= 0 || m_CastShape >= 0 || m_CapsuleDirection >= 0 || m_UpdateMode >= 0
            || Holds(m_TimeStep) || Holds(m_MaxTime) || Holds(m_TerminalSpeed) || Holds(m_RiseGravityMultiplier)
            || Holds(m_FallGravityMultiplier) || Holds(m_ProbeOffset.x) || Holds(m_ProbeOffset.y) || Holds(m_ProbeRadius)
            || Holds(m_ProbeSize.x) || Holds(m_ProbeSize.y) || Holds(m_MaxGroundAngle) || Holds(m_ImminentLeadTime);

        // Each legacy value the file held replaces m_Settings' (the default, as 0.1.0 data has no m_Settings); then the clamps.
        void MigrateLegacyFields()
        {
            if (m_MotionModel >= 0)
                m_Settings.Model = m_MotionModel;
            m_Settings.TimeStep = Pick(m_TimeStep, m_Settings.TimeStep);
            if (m_MaxSteps >= 0)
                m_Settings.MaxSteps = m_MaxSteps;
            m_Settings.MaxTime = Pick(m_MaxTime, m_Settings.MaxTime);
            m_Settings.TerminalSpeed = Pick(m_TerminalSpeed, m_Settings.TerminalSpeed);
            m_Settings.RiseGravityMultiplier = Pick(m_RiseGravityMultiplier, m_Settings.RiseGravityMultiplier);
            m_Settings.FallGravityMultiplier = Pick(m_FallGravityMultiplier, m_Settings.FallGravityMultiplier);
            m_Settings.GroundLayers = m_GroundLayers;
            if (m_CastShape >= 0)
                m_Settings.CastShape = m_CastShape;
            m_Settings.ProbeOffset = new Vector2(Pick(m_ProbeOffset.x, m_Settings.ProbeOffset.x), Pick(m_ProbeOffset.y, m_Settings.ProbeOffset.y));
            m_Settings.ProbeRadius = Pick(m_ProbeRadius, m_Settings.ProbeRadius);
            m_Settings.ProbeSize = new Vector2(Pick(m_ProbeSize.x, m_Settings.ProbeSize.x), Pick(m_ProbeSize.y, m_Settings.ProbeSize.y));
            if (m_CapsuleDirection >= 0)
                m_Settings.CapsuleDirection = m_CapsuleDirection;
            m_Settings.MaxGroundAngle = Pick(m_MaxGroundAngle, m_Settings.MaxGroundAngle);
            m_Settings.IncludeTriggers = m_IncludeTriggers;
            m_Settings.OneWayPlatforms = m_OneWayPlatforms;
            if (m_UpdateMode >= 0)
                m_Settings.UpdateMode = m_UpdateMode;
            m_Settings.ImminentLeadTime = Pick(m_ImminentLeadTime, m_Settings.ImminentLeadTime);
            m_Settings.Validate();
        }

        // The legacy fields back to their initial values, so a saved file carries no copy of the settings.
        void ForgetLegacyFields()
        {
            m_MotionModel = (MotionModel)k_Absent;
            m_TimeStep = k_AbsentFloat;
            m_MaxSteps = k_Absent;
            m_MaxTime = k_AbsentFloat;
            m_TerminalSpeed = k_AbsentFloat;
            m_RiseGravityMultiplier = k_AbsentFloat;
            m_FallGravityMultiplier = k_AbsentFloat;
            m_GroundLayers = k_LegacyDefaults.GroundLayers;
            m_CastShape = (CastShape)k_Absent;
            m_ProbeOffset = k_AbsentVector;
            m_ProbeRadius = k_AbsentFloat;
            m_ProbeSize = k_AbsentVector;
            m_CapsuleDirection = (CapsuleDirection2D)k_Absent;
            m_MaxGroundAngle = k_AbsentFloat;
            m_IncludeTriggers = k_LegacyDefaults.IncludeTriggers;
            m_OneWayPlatforms = k_LegacyDefaults.OneWayPlatforms;
            m_UpdateMode = (PredictionUpdateMode)k_Absent;
            m_ImminentLeadTime = k_AbsentFloat;
        }

        static bool Holds(float legacy) => !float.IsNegativeInfinity(legacy);

        // A NaN from the file counts as a value: Validate turns it into the default.
        static float Pick(float legacy, float current) => Holds(legacy) ? legacy : current;
    }
}
